package org.starl.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.atomic.AtomicReference;
import org.starl.runtime.RobotHost;
import org.starl.runtime.net.MessengerStats;
import org.starl.runtime.net.UdpTransport;
import org.starl.runtime.platform.PlatformParameters;
import org.starl.runtime.platform.RobotLink;
import org.starl.runtime.position.FeedPositionSource;
import org.starl.runtime.program.ProgramFactory;
import org.starl.runtime.time.WallClock;
import org.starl.runtime.trace.ShiftedTrace;
import org.starl.runtime.trace.TraceSink;
import org.starl.runtime.trace.TraceWriter;

/**
 * One real robot run by {@code starl run}, as its config says: the platform's link (a Create
 * on its serial device, a drone over UDP), UDP shared memory with the group key and the
 * position feed with the config's senders, team and plausibility, wired by a
 * {@link RobotHost}. The program starts at the first position fix. {@link #stop} halts the
 * program and controller, parks the robot (Create: drive 0, passive; drone: land) and closes
 * everything.
 *
 * <p>What is {@code starl run}'s own is here: the trace's header and end, every line on
 * standard error, and what the robot refuses, counted ({@link RejectionCounts}): a status line
 * every status period, a summary when it stops, and a {@code rejected} event in the trace
 * whenever the counts changed at a status line, and once more before the {@code end}.
 */
final class RealRobot {
    private static final long TRACE_FLUSH_PERIOD_MICROS = 200_000;
    /** A peer counts as heard in the status line if a message of it was taken this recently. */
    static final long PEER_HEARD_WITHIN_MICROS = 2_000_000;

    private final RobotConfig config;
    private final PrintWriter log;
    private final TraceWriter trace;
    private final AtomicReference<String> fatal = new AtomicReference<>();
    private final CountDownLatch fatalSignal;
    private final long statusPeriodMicros;
    private WallClock clock;
    private long originMicros;
    private FeedPositionSource positions;
    private RobotHost host;
    private RejectionCounts tracedCounts;
    private ShiftedTrace sink;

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
        originMicros = clock.nowMicros();
        PlatformParameters parameters = config.platform().defaults();
        TraceSink base = TraceSink.NONE;
        if (trace != null) {
            trace.header("starl-run robot " + config.id(), config.id(), List.of(new TraceWriter.RobotHeader(
                    config.id(), config.platform().name(), parameters.qdMm(), parameters.dtS(),
                    parameters.radiusMm(), parameters.dims())));
            base = trace.forRobot(config.id());
        }
        sink = new ShiftedTrace(base, originMicros);
        RobotLink link = null;
        UdpTransport transport = null;
        try {
            link = config.link().open(clock);
            transport = UdpTransport.open(config.udp(), clock);
            positions = FeedPositionSource.open(new FeedPositionSource.Settings(config.feed(), config.feedName(),
                    config.sources(), config.staleMicros(), config.team(), config.bodyRadiusMm(),
                    config.robotFixes(), config.otherFixes()), clock);
            host = RobotHost.builder(config.id(), config.robots(), config.platform(), clock)
                    .link(link)
                    .positions(positions)
                    .transport(transport)
                    .group(config.groupId(), config.key())
                    .program(program)
                    .world(config.worldMin(), config.worldMax(), config.obstacles())
                    .inputs(config.inputs())
                    .trace(sink)
                    .log(this::say)
                    .onFailure(this::fail)
                    .build();
        } catch (IOException | RuntimeException e) {
            closeUnwired(link, transport);
            throw e;
        }
        if (config.sources().acceptsAny()) {
            say("warning: positions.sources is not set: position fixes are believed from any sender");
        } else {
            say("position fixes are believed only from " + config.sources());
        }
        clock.execute(() -> {
            host.start();
            if (trace != null) {
                clock.schedulePeriodic(TRACE_FLUSH_PERIOD_MICROS, TRACE_FLUSH_PERIOD_MICROS, trace::flush);
            }
            if (statusPeriodMicros > 0) {
                clock.schedulePeriodic(statusPeriodMicros, statusPeriodMicros, this::status);
            }
        });
    }

    /** What {@link #open} opened before it failed, closed: no host owns it. */
    private void closeUnwired(RobotLink link, UdpTransport transport) {
        if (positions != null) {
            positions.close();
            positions = null;
        }
        if (transport != null) {
            transport.close();
        }
        clock.close();
        if (link != null) {
            link.close();
        }
    }

    /** The counts so far; on the clock, or once it has stopped. */
    RejectionCounts counts() {
        if (host == null) {
            return null;
        }
        MessengerStats stats = host.messengerStats();
        return new RejectionCounts(stats.rejected(), stats.transport().dropped(), positions.malformedLines(),
                positions.foreignDatagrams(), positions.implausibleOwnFixes(), positions.implausibleNeighbourFixes(),
                positions.ignoredBodies());
    }

    /** The status line; on the clock. */
    private void status() {
        long now = clock.nowMicros();
        RejectionCounts counts = counts();
        String fixAge = positions.hasFix()
                ? String.format(Locale.ROOT, "fix %.2f s old", (now - positions.lastFixMicros()) / 1e6) : "no fix yet";
        String line = String.format(Locale.ROOT, "t=%d s  %s  peers %d/%d  %s", (now - originMicros) / 1_000_000,
                fixAge, host.peersHeard().heardWithin(PEER_HEARD_WITHIN_MICROS), config.robots() - 1,
                counts.describe());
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

    /** A line of the robot's: into the trace and on standard error. */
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
        long end = clock == null ? 0 : clock.nowMicros();
        if (host != null) {
            host.stop(reason);
            end = clock.nowMicros();
            host.close();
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
}
