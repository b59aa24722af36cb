package org.starl.platforms.android;

import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.InetSocketAddress;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.function.Consumer;
import org.starl.platforms.irobotcreate.CreateKinematics;
import org.starl.platforms.irobotcreate.HeldCreate;
import org.starl.platforms.irobotcreate.IRobotCreate;
import org.starl.platforms.irobotcreate.driver.CreateDriver;
import org.starl.runtime.RobotRuntime;
import org.starl.runtime.control.ControllerFactory;
import org.starl.runtime.coord.CoordConfig;
import org.starl.runtime.dsm.DsmConfig;
import org.starl.runtime.geom.Workspace;
import org.starl.runtime.net.FrameCodec;
import org.starl.runtime.net.Messenger;
import org.starl.runtime.net.PeersHeard;
import org.starl.runtime.net.UdpConfig;
import org.starl.runtime.net.UdpTransport;
import org.starl.runtime.plan.PlannerSettings;
import org.starl.runtime.plan.ThreadedPlanning;
import org.starl.runtime.platform.PlatformParameters;
import org.starl.runtime.position.FeedNeighbours;
import org.starl.runtime.position.FixPlausibility;
import org.starl.runtime.position.PlausibleTrack;
import org.starl.runtime.position.PositionFeed;
import org.starl.runtime.position.PositionWatchdog;
import org.starl.runtime.program.ProgramFactory;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.WallClock;
import org.starl.runtime.trace.TraceSink;

/**
 * An iRobot Create driven from a phone: the Create driver on the given streams (the Bluetooth
 * link), UDP shared memory, threaded planning and the position feed with its watchdog, wired
 * into a {@link RobotRuntime}. The program starts at the first position fix; while fixes are
 * stale the wheels are stopped and drive commands dropped.
 */
public final class PhoneRobot implements AutoCloseable {
    private final IRobotCreate platform = new IRobotCreate();
    private final WallClock clock;
    private final CreateDriver driver;
    private final HeldCreate wheels;
    private final UdpTransport transport;
    private final ThreadedPlanning planning;
    private final RobotRuntime runtime;
    private final PositionWatchdog watchdog;
    private final PositionFeed feed;
    private final PeersHeard heard;
    private boolean started;

    /**
     * Wires and starts the robot; the program waits for the first fix.
     *
     * @param log receives one line per event worth telling (first fix, fixes lost, failures)
     */
    public PhoneRobot(PhoneConfig config, ProgramFactory program, InputStream fromCreate, OutputStream toCreate,
                      TraceSink trace, Consumer<String> log) throws IOException {
        clock = new WallClock("starl-robot-" + config.id(), e -> log.accept("uncaught " + e));
        driver = new CreateDriver(fromCreate, toCreate, new CreateKinematics(platform.modelSettings().axleMm()));
        driver.sensors().startReader("starl-create-reader");
        driver.motion().startSafe();
        wheels = new HeldCreate(driver.motion());
        transport = UdpTransport.open(UdpConfig.unicast(config.id(), new InetSocketAddress(config.port()),
                config.peers()), clock);
        heard = new PeersHeard(new Messenger(transport, new FrameCodec(config.groupId(), config.key(), config.id()),
                clock.nowMicros() / 1_000_000L), config.peers().size(), clock);
        RandomSource random = RandomSource.seeded(config.id());
        planning = new ThreadedPlanning(clock, random.split(), "starl-planner-" + config.id());
        PlatformParameters parameters = platform.defaults();
        // The phone's config names no team: every other body of the feed is avoided as one that does not avoid.
        FixPlausibility plausibility = FixPlausibility.forPlatform(parameters, config.staleMicros());
        PlausibleTrack ownFixes = new PlausibleTrack(plausibility);
        FeedNeighbours neighbours = new FeedNeighbours(new java.util.LinkedHashMap<>(), parameters.radiusMm(),
                config.staleMicros(), clock, plausibility, plausibility.forOtherBodies());
        runtime = new RobotRuntime(new RobotRuntime.Parts(config.id(), config.peers().size(), clock, heard,
                platform, parameters, new Workspace(config.worldMin(), config.worldMax(), parameters.dims()), wheels,
                planning, program, config.inputs(), config.obstacles(), random, trace, DsmConfig.DEFAULT,
                PlannerSettings.forPlatform(platform), ControllerFactory.REACH_AVOID, CoordConfig.DEFAULT,
                neighbours));
        watchdog = new PositionWatchdog(clock, config.staleMicros(), new PositionWatchdog.Listener() {
            @Override
            public void stale() {
                wheels.hold();
                if (started) {
                    runtime.positionLost();
                }
                log.accept("no position fix: holding the robot");
            }

            @Override
            public void distrusted() {
                wheels.hold();
                if (started) {
                    runtime.positionLost();
                }
                log.accept("implausible position fixes: holding the robot");
            }

            @Override
            public void fresh() {
                if (!started) {
                    started = true;
                    log.accept("first position fix: the program starts");
                    runtime.start();
                } else {
                    runtime.positionRegained();
                }
                wheels.release();
            }
        });
        feed = PositionFeed.open(new InetSocketAddress(config.feedPort()), config.feedName(), clock, fix -> {
            if (!ownFixes.offer(fix.position(), clock.nowMicros()).accepted()) {
                watchdog.implausible();
                return;
            }
            runtime.positionPort().record(fix.position(), fix.yawRad());
            watchdog.fixed();
        }, neighbours::fixed, e -> log.accept("the position feed failed: " + e.getMessage()));
        clock.execute(watchdog::start);
    }

    /** The robot's stack. */
    public RobotRuntime runtime() {
        return runtime;
    }

    /** When each peer was last heard from. */
    public PeersHeard peersHeard() {
        return heard;
    }

    /** The robot's clock: its time, and the one thread that may touch the stack ({@link WallClock#execute}). */
    public WallClock clock() {
        return clock;
    }

    /** Stops the robot for good: program and controller halt, wheels stop, the Create goes passive. */
    @Override
    public void close() {
        CountDownLatch stopped = new CountDownLatch(1);
        clock.execute(() -> {
            try {
                watchdog.stop();
                wheels.hold();
                runtime.shutDown();
            } finally {
                stopped.countDown();
            }
        });
        try {
            stopped.await(5, TimeUnit.SECONDS);
            feed.close();
            planning.close();
            transport.close();
            clock.close();
            clock.awaitTermination(5000);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        driver.motion().stop();
        driver.motion().start();
        driver.close();
    }
}
