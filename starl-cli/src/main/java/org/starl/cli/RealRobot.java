package org.starl.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicReference;
import org.starl.runtime.RobotRuntime;
import org.starl.runtime.control.ControllerFactory;
import org.starl.runtime.coord.CoordConfig;
import org.starl.runtime.dsm.DsmConfig;
import org.starl.runtime.geom.Workspace;
import org.starl.runtime.net.FrameCodec;
import org.starl.runtime.net.Messenger;
import org.starl.runtime.net.MessengerStats;
import org.starl.runtime.net.PeersHeard;
import org.starl.runtime.net.UdpTransport;
import org.starl.runtime.plan.PlannerSettings;
import org.starl.runtime.plan.ThreadedPlanning;
import org.starl.runtime.platform.PlatformParameters;
import org.starl.runtime.platform.RobotLink;
import org.starl.runtime.position.FeedNeighbours;
import org.starl.runtime.position.PlausibleTrack;
import org.starl.runtime.position.PositionFeed;
import org.starl.runtime.position.PositionFix;
import org.starl.runtime.position.PositionWatchdog;
import org.starl.runtime.program.ProgramFactory;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.Clock;
import org.starl.runtime.time.WallClock;
import org.starl.runtime.trace.ShiftedTrace;
import org.starl.runtime.trace.TraceSink;
import org.starl.runtime.trace.TraceWriter;

/**
 * One real robot run by {@code starl run}: wall clock, UDP shared memory with the group key,
 * the platform's driver (a Create on its serial device, a drone over UDP), threaded planning
 * and the position feed with its watchdog, wired into a {@link RobotRuntime}. The program
 * starts at the first position fix. {@link #stop} halts the program and controller, parks the
 * robot (Create: drive 0, passive; drone: land) and closes everything.
 *
 * <p>What the robot refuses is counted ({@link RejectionCounts}): a status line on standard
 * error every status period, a summary when it stops, and a {@code rejected} event in the
 * trace whenever the counts changed at a status line, and once more before the {@code end}.
 */
final class RealRobot {
    private static final long HEALTH_PERIOD_MICROS = 200_000;
    /** A peer counts as heard in the status line if a message of it was taken this recently. */
    static final long PEER_HEARD_WITHIN_MICROS = 2_000_000;
    private static final long STOP_TIMEOUT_MS = 5_000;
    private static final long PARK_POLL_MICROS = 50_000;
    private static final long PARK_TIMEOUT_MS = 8_000;

    private final RobotConfig config;
    private final PrintWriter log;
    private final TraceWriter trace;
    private final AtomicReference<String> fatal = new AtomicReference<>();
    private final CountDownLatch fatalSignal;
    private final long statusPeriodMicros;
    private WallClock clock;
    private long originMicros;
    private Messenger messenger;
    private PeersHeard peers;
    private FeedNeighbours neighbours;
    private PlausibleTrack ownFixes;
    private RejectionCounts tracedCounts;
    private RobotLink hardware;
    private UdpTransport transport;
    private ThreadedPlanning planning;
    private PositionFeed feed;
    private PositionWatchdog watchdog;
    private RobotRuntime runtime;
    private ShiftedTrace sink;
    private boolean started;

    /**
     * @param fatalSignal        counted down when the run must end because something failed
     * @param statusPeriodMicros time between status lines on {@code log}; 0 for none
     */
    RealRobot(RobotConfig config, TraceWriter trace, PrintWriter log, CountDownLatch fatalSignal,
              long statusPeriodMicros) {
        this.config = config;
        this.trace = trace;
        this.log = log;
        this.fatalSignal = fatalSignal;
        this.statusPeriodMicros = statusPeriodMicros;
    }

    /** Why the run failed, or null. */
    String fatalReason() {
        return fatal.get();
    }

    /** Opens the device and sockets and wires the robot; the program waits for the first fix. */
    void open(ProgramFactory program) throws IOException {
        clock = new WallClock("starl-robot-" + config.id(), e -> fail("uncaught " + e));
        long origin = clock.nowMicros();
        originMicros = origin;
        PlatformParameters parameters = config.platform().defaults();
        TraceSink base = TraceSink.NONE;
        if (trace != null) {
            trace.header("starl-run robot " + config.id(), config.id(), List.of(new TraceWriter.RobotHeader(
                    config.id(), config.platform().name(), parameters.qdMm(), parameters.dtS(),
                    parameters.radiusMm(), parameters.dims())));
            base = trace.forRobot(config.id());
        }
        sink = new ShiftedTrace(base, origin);
        hardware = config.link().open(clock);
        transport = UdpTransport.open(config.udp(), clock);
        messenger = new Messenger(transport, new FrameCodec(config.groupId(), config.key(), config.id()),
                origin / 1_000_000L);
        peers = new PeersHeard(messenger, config.robots(), clock);
        RandomSource random = RandomSource.seeded(config.id());
        planning = new ThreadedPlanning(clock, random.split(), "starl-planner-" + config.id());
        Workspace workspace = new Workspace(config.worldMin(), config.worldMax(), parameters.dims());
        ownFixes = new PlausibleTrack(config.robotFixes());
        neighbours = new FeedNeighbours(config.team(), config.bodyRadiusMm(), config.staleMicros(), clock,
                config.robotFixes(), config.otherFixes());
        runtime = new RobotRuntime(new RobotRuntime.Parts(config.id(), config.robots(), clock, peers,
                config.platform(), parameters, workspace, hardware.actuators(), planning, program, config.inputs(),
                config.obstacles(), random, sink, DsmConfig.DEFAULT, PlannerSettings.forPlatform(config.platform()),
                ControllerFactory.REACH_AVOID, CoordConfig.DEFAULT, neighbours));
        watchdog = new PositionWatchdog(clock, config.staleMicros(), new PositionWatchdog.Listener() {
            @Override
            public void stale() {
                hardware.hold();
                if (started) {
                    runtime.positionLost();
                }
                say("no position fix for " + config.staleMicros() / 1000 + " ms: holding the robot");
            }

            @Override
            public void distrusted() {
                hardware.hold();
                if (started) {
                    runtime.positionLost();
                }
                say(PositionWatchdog.DISTRUST_AFTER + " implausible position fixes within " + config.staleMicros() / 1000
                        + " ms: the feed is not trusted, holding the robot");
            }

            @Override
            public void fresh() {
                hardware.release();
                if (!started) {
                    started = true;
                    say("first position fix: the program starts");
                    runtime.start();
                } else {
                    runtime.positionRegained();
                    say("position fixes are back: moving again");
                }
            }
        });
        feed = PositionFeed.open(config.feed(), config.feedName(), config.sources(), clock, this::fixed,
                neighbours::fixed, e -> fail("the position feed failed: " + e.getMessage()));
        if (config.sources().acceptsAny()) {
            say("warning: positions.sources is not set: position fixes are believed from any sender");
        } else {
            say("position fixes are believed only from " + config.sources());
        }
        clock.execute(() -> {
            watchdog.start();
            clock.schedulePeriodic(HEALTH_PERIOD_MICROS, HEALTH_PERIOD_MICROS, this::health);
            if (statusPeriodMicros > 0) {
                clock.schedulePeriodic(statusPeriodMicros, statusPeriodMicros, this::status);
            }
        });
    }

    private void fixed(PositionFix fix) {
        if (!ownFixes.offer(fix.position(), clock.nowMicros()).accepted()) {
            watchdog.implausible();
            return;
        }
        runtime.positionPort().record(fix.position(), fix.yawRad());
        watchdog.fixed();
    }

    /** The counts so far; on the clock, or once it has stopped. */
    RejectionCounts counts() {
        if (messenger == null || ownFixes == null || neighbours == null) {
            return null;
        }
        MessengerStats stats = messenger.stats();
        return new RejectionCounts(stats.rejected(), stats.transport().dropped(), feed == null ? 0 : feed.malformed(),
                feed == null ? 0 : feed.foreign(), ownFixes.implausible(), neighbours.implausible(),
                neighbours.ignoredBodies());
    }

    /** The status line; on the clock. */
    private void status() {
        long now = clock.nowMicros();
        RejectionCounts counts = counts();
        String fixAge = ownFixes.hasFix()
                ? String.format(Locale.ROOT, "fix %.2f s old", (now - ownFixes.lastMicros()) / 1e6) : "no fix yet";
        String line = String.format(Locale.ROOT, "t=%d s  %s  peers %d/%d  %s", (now - originMicros) / 1_000_000,
                fixAge, peers.heardWithin(PEER_HEARD_WITHIN_MICROS), config.robots() - 1, counts.describe());
        synchronized (log) {
            log.println("starl run: robot " + config.id() + ": " + line);
            log.flush();
        }
        if (!counts.equals(tracedCounts)) {
            traceCounts(now, counts);
        }
    }

    private void traceCounts(long nowMicros, RejectionCounts counts) {
        if (trace != null) {
            trace.rejected(sink.shift(nowMicros), config.id(), counts.frameFields(), counts.droppedDatagrams(),
                    counts.feedFields());
        }
        tracedCounts = counts;
    }

    private void health() {
        String failure = hardware.failure();
        if (failure != null) {
            fail(failure);
        }
        if (trace != null) {
            trace.flush();
        }
    }

    private void say(String text) {
        sink.log(clock.nowMicros(), text);
        synchronized (log) {
            log.println("starl run: robot " + config.id() + ": " + text);
            log.flush();
        }
    }

    private void fail(String reason) {
        if (fatal.compareAndSet(null, reason)) {
            synchronized (log) {
                log.println("starl run: robot " + config.id() + ": " + reason);
                log.flush();
            }
            fatalSignal.countDown();
        }
    }

    /** Stops the robot for good: program and controller halt, the robot is parked (Create: drive 0, passive; drone: land). */
    void stop(String reason) throws InterruptedException {
        if (clock != null) {
            CountDownLatch stopped = new CountDownLatch(1);
            clock.execute(() -> {
                try {
                    if (watchdog != null) {
                        watchdog.stop();
                    }
                    if (runtime != null) {
                        runtime.shutDown();
                    }
                    if (hardware != null) {
                        hardware.park();
                    }
                } finally {
                    stopped.countDown();
                }
            });
            if (!stopped.await(STOP_TIMEOUT_MS, TimeUnit.MILLISECONDS)) {
                log.println("starl run: robot " + config.id() + ": the robot's thread did not stop in time");
            }
        }
        awaitParked();
        if (feed != null) {
            feed.close();
        }
        if (planning != null) {
            planning.close();
        }
        if (transport != null) {
            transport.close();
        }
        long end = clock == null ? 0 : clock.nowMicros();
        if (clock != null) {
            clock.close();
            clock.awaitTermination(STOP_TIMEOUT_MS);
        }
        if (hardware != null) {
            hardware.close();
        }
        RejectionCounts counts = counts();
        if (counts != null) {
            synchronized (log) {
                log.println("starl run: robot " + config.id() + ": summary after "
                        + String.format(Locale.ROOT, "%.1f", sink.shift(end) / 1e6) + " s: " + counts.describe());
                log.flush();
            }
        }
        if (trace != null && sink != null) {
            if (counts != null) {
                traceCounts(end, counts);
            }
            trace.end(sink.shift(end), reason);
        }
    }

    /** Lets the clock run until the robot is safe (the drone has landed), for a bounded time. */
    private void awaitParked() throws InterruptedException {
        if (hardware == null) {
            return;
        }
        CountDownLatch parked = new CountDownLatch(1);
        Clock.TaskHandle poll = clock.schedulePeriodic(0, PARK_POLL_MICROS, () -> {
            if (hardware.parked()) {
                parked.countDown();
            }
        });
        if (!parked.await(PARK_TIMEOUT_MS, TimeUnit.MILLISECONDS)) {
            say("the robot did not report itself parked within " + PARK_TIMEOUT_MS + " ms");
        }
        poll.cancel();
    }
}
