package org.starl.runtime;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.function.Consumer;
import org.starl.runtime.control.ControllerFactory;
import org.starl.runtime.coord.CoordConfig;
import org.starl.runtime.dsm.DsmConfig;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.Workspace;
import org.starl.runtime.net.FrameCodec;
import org.starl.runtime.net.GroupKey;
import org.starl.runtime.net.Messenger;
import org.starl.runtime.net.MessengerStats;
import org.starl.runtime.net.PeersHeard;
import org.starl.runtime.net.TagMemo;
import org.starl.runtime.net.Transport;
import org.starl.runtime.plan.PlannerSettings;
import org.starl.runtime.plan.PlanningService;
import org.starl.runtime.plan.ThreadedPlanning;
import org.starl.runtime.platform.Actuators;
import org.starl.runtime.platform.Platform;
import org.starl.runtime.platform.PlatformParameters;
import org.starl.runtime.platform.RobotLink;
import org.starl.runtime.position.PositionSource;
import org.starl.runtime.program.ProgramFactory;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.Clock;
import org.starl.runtime.time.WallClock;
import org.starl.runtime.trace.TraceSink;

/**
 * The one place a robot is wired, on hardware and in the simulator alike: from its clock, its
 * {@link Transport} (with the group key), its {@link PositionSource} and what it drives — a
 * real robot's {@link RobotLink} or, in the simulator, a plant model's {@link Actuators} — it
 * makes the {@link Messenger}, the planning service and the {@link RobotRuntime}, and connects
 * the position source to them. Everything else has a default ({@link Builder}).
 *
 * <p>The position source decides when the robot moves: the program starts when it first says
 * the position is known ({@link #start()} waits for that), the controller holds the robot
 * while it is lost, and carries on when it is known again.
 *
 * <p><b>One hold for a stale feed.</b> When the position is lost, the host tells the controller
 * ({@link RobotRuntime#positionLost()}), and that is the one hold: the controller abandons its
 * plan, clears {@code active}, holds the tracker (a Create's wheels stop, a drone hovers and
 * forgets its velocity estimate) and steps it no more until the position is known again. The
 * link is not told as well, which would stop the robot a second time: its switch
 * ({@link RobotLink#release()}) keeps the actuators still from the moment it opens until the
 * first fix, when no controller runs yet, and the link holds again only to park at the end.
 * The controller is the layer that holds because only it knows the call in progress, and
 * because it holds the same way whatever it drives, a link or a plant model.
 *
 * <p>Threads: {@link #start()} runs on the robot's clock; {@link #stop()} and {@link #close()}
 * are for a real robot, whose clock is a {@link WallClock} with a thread of its own.
 *
 * <p>Its length is one concept, the wiring of one robot: most of it is the {@link Builder}'s
 * list of parts and their defaults.
 */
public final class RobotHost {
    /** How often a link is asked whether it failed. */
    static final long HEALTH_PERIOD_MICROS = 200_000;
    private static final long STOP_TIMEOUT_MS = 5_000;
    private static final long PARK_POLL_MICROS = 50_000;
    /** How long a link may take to report itself parked (a drone landing). */
    static final long PARK_TIMEOUT_MS = 8_000;

    private final int robotId;
    private final Clock clock;
    private final RobotLink link;
    private final PositionSource positions;
    private final Transport transport;
    private final Messenger messenger;
    private final PeersHeard peers;
    private final PlanningService planning;
    private final Workspace workspace;
    private final RobotRuntime runtime;
    private final Consumer<String> log;
    private final Consumer<String> failure;
    private final AtomicBoolean failed = new AtomicBoolean();
    private Clock.TaskHandle health;
    private boolean started;

    private RobotHost(Builder b) {
        robotId = b.robotId;
        clock = b.clock;
        link = b.link;
        positions = b.positions;
        transport = b.transport;
        log = b.log;
        failure = b.failure;
        PlatformParameters parameters = b.parameters == null ? b.platform.defaults() : b.parameters;
        messenger = new Messenger(transport, new FrameCodec(b.groupId, b.key, robotId, b.verifiedTags),
                clock.nowMicros() / 1_000_000L);
        peers = new PeersHeard(messenger, b.participants, clock);
        // The planner's stream first, then the runtime's: the order every robot, real or simulated, splits in.
        planning = b.planning.open(clock, b.random.split());
        workspace = new Workspace(b.worldMin, b.worldMax, parameters.dims());
        Actuators actuators = link != null ? link.actuators() : b.actuators;
        runtime = new RobotRuntime(new RobotRuntime.Parts(robotId, b.participants, clock, peers, b.platform,
                parameters, workspace, actuators, planning, b.program, b.inputs, b.obstacles, b.random, b.trace,
                b.dsmConfig, b.plannerSettings == null ? PlannerSettings.forPlatform(b.platform) : b.plannerSettings,
                b.controllers, b.coordConfig, positions.neighbours()));
        positions.connect(new Fixes());
    }

    /**
     * A robot to wire: participant {@code robotId} of {@code participants}, of {@code platform},
     * on {@code clock}. Set what it drives ({@link Builder#link} or {@link Builder#actuators}),
     * {@link Builder#positions}, {@link Builder#transport}, {@link Builder#group},
     * {@link Builder#program} and {@link Builder#world}; the rest has defaults.
     */
    public static Builder builder(int robotId, int participants, Platform platform, Clock clock) {
        return new Builder(robotId, participants, platform, clock);
    }

    /**
     * Starts the robot: the position source is started, and the program starts when it first
     * says the position is known (a pushed source: now). A link is watched for failures from
     * now on. Call once, on the clock.
     */
    public void start() {
        positions.start();
        if (link != null) {
            health = clock.schedulePeriodic(HEALTH_PERIOD_MICROS, HEALTH_PERIOD_MICROS, this::checkLink);
        }
    }

    /** True once the program has started (the first fix came). On the clock. */
    public boolean started() {
        return started;
    }

    /** The robot's stack. */
    public RobotRuntime runtime() {
        return runtime;
    }

    /** The robot's world, measured as its platform measures (in the plane or in space). */
    public Workspace workspace() {
        return workspace;
    }

    /** When each peer was last heard from; any thread. */
    public PeersHeard peersHeard() {
        return peers;
    }

    /** What the messenger and its transport counted so far. */
    public MessengerStats messengerStats() {
        return messenger.stats();
    }

    /**
     * Stops the robot for good, from a thread other than the clock's: the position source falls
     * silent, program and controller halt, a link parks the robot (Create: drive 0, passive;
     * drone: land), and this waits until the link reports it parked, for at most
     * {@value #PARK_TIMEOUT_MS} ms. What took too long is logged. The trace records the program's
     * stop, with {@code reason}, at the moment it halts.
     */
    public void stop(String reason) throws InterruptedException {
        CountDownLatch stopped = new CountDownLatch(1);
        clock.execute(() -> {
            try {
                positions.stop();
                if (health != null) {
                    health.cancel();
                }
                runtime.shutDown(reason);
                if (link != null) {
                    link.park();
                }
            } finally {
                stopped.countDown();
            }
        });
        if (!stopped.await(STOP_TIMEOUT_MS, TimeUnit.MILLISECONDS)) {
            log.accept("the robot's thread did not stop in time");
        }
        if (link != null) {
            awaitParked();
        }
    }

    /** Lets the clock run until the robot is safe (the drone has landed), for a bounded time. */
    private void awaitParked() throws InterruptedException {
        CountDownLatch parked = new CountDownLatch(1);
        Clock.TaskHandle poll = clock.schedulePeriodic(0, PARK_POLL_MICROS, () -> {
            if (link.parked()) {
                parked.countDown();
            }
        });
        if (!parked.await(PARK_TIMEOUT_MS, TimeUnit.MILLISECONDS)) {
            log.accept("the robot did not report itself parked within " + PARK_TIMEOUT_MS + " ms");
        }
        poll.cancel();
    }

    /**
     * After {@link #stop()}: closes the position source, the planner, the transport, the
     * clock's thread (a {@link WallClock}'s) and then the link, which may need the clock until
     * it stops.
     */
    public void close() throws InterruptedException {
        positions.close();
        planning.close();
        transport.close();
        if (clock instanceof WallClock wall) {
            wall.close();
            wall.awaitTermination(STOP_TIMEOUT_MS);
        }
        if (link != null) {
            link.close();
        }
    }

    private void checkLink() {
        String reason = link.failure();
        if (reason != null) {
            fail(reason);
        }
    }

    private void fail(String reason) {
        if (failed.compareAndSet(false, true)) {
            failure.accept(reason);
        }
    }

    /** What the position source says, acted on. */
    private final class Fixes implements PositionSource.Robot {
        @Override
        public void fixed(ItemPosition position, double yawRad) {
            runtime.positionPort().record(position, yawRad);
        }

        @Override
        public void known() {
            if (!started) {
                started = true;
                if (link != null) {
                    link.release();
                }
                log.accept("first position fix: the program starts");
                runtime.start();
            } else {
                runtime.positionRegained();
                log.accept("position fixes are back: moving again");
            }
        }

        @Override
        public void lost(String why) {
            if (started) {
                runtime.positionLost();
            }
            log.accept(why + ": holding the robot");
        }

        @Override
        public void failed(String reason) {
            fail(reason);
        }
    }

    /** Makes a robot's planning service, given the robot's clock and the planner's random stream. */
    @FunctionalInterface
    public interface PlanningFactory {
        /** The service; {@link RobotHost#close()} closes it. */
        PlanningService open(Clock clock, RandomSource random);
    }

    /** What a robot is made of, with defaults for all but its clock, drive, positions, network, program and world. */
    public static final class Builder {
        private final int robotId;
        private final int participants;
        private final Platform platform;
        private final Clock clock;
        private RobotLink link;
        private Actuators actuators;
        private PositionSource positions;
        private Transport transport;
        private int groupId;
        private GroupKey key;
        private TagMemo verifiedTags;
        private ProgramFactory program;
        private ItemPosition worldMin;
        private ItemPosition worldMax;
        private Obstacles obstacles = Obstacles.NONE;
        private List<ItemPosition> inputs = new ArrayList<>();
        private PlatformParameters parameters;
        private RandomSource random;
        private PlanningFactory planning;
        private TraceSink trace = TraceSink.NONE;
        private DsmConfig dsmConfig = DsmConfig.DEFAULT;
        private CoordConfig coordConfig = CoordConfig.DEFAULT;
        private ControllerFactory controllers = ControllerFactory.REACH_AVOID;
        private PlannerSettings plannerSettings;
        private Consumer<String> log = text -> { };
        private Consumer<String> failure = reason -> { };

        private Builder(int robotId, int participants, Platform platform, Clock clock) {
            this.robotId = robotId;
            this.participants = participants;
            this.platform = Objects.requireNonNull(platform, "platform");
            this.clock = Objects.requireNonNull(clock, "clock");
            this.random = RandomSource.seeded(robotId);
            this.planning = (c, r) -> new ThreadedPlanning(c, r, "starl-planner-" + robotId);
        }

        /** A real robot: the tracker drives the link's actuators; the link is released at the first fix and parked at the end. */
        public Builder link(RobotLink link) {
            this.link = link;
            return this;
        }

        /** A simulated robot: the tracker drives {@code actuators} (a plant model's). */
        public Builder actuators(Actuators actuators) {
            this.actuators = actuators;
            return this;
        }

        /** Where the robot's fixes and its neighbours come from. */
        public Builder positions(PositionSource positions) {
            this.positions = positions;
            return this;
        }

        /** How datagrams reach the group; {@link RobotHost#close()} closes it. */
        public Builder transport(Transport transport) {
            this.transport = transport;
            return this;
        }

        /** The group id every frame carries, and the key frames are authenticated with. */
        public Builder group(int groupId, GroupKey key) {
            this.groupId = groupId;
            this.key = key;
            return this;
        }

        /** Tags verified once for every robot of {@code verifiedTags} (the simulator's); default: none shared. */
        public Builder verifiedTags(TagMemo verifiedTags) {
            this.verifiedTags = verifiedTags;
            return this;
        }

        /** The program the robot runs. */
        public Builder program(ProgramFactory program) {
            this.program = program;
            return this;
        }

        /** The workspace's corners and the obstacles {@code getObstacles()} returns. */
        public Builder world(ItemPosition min, ItemPosition max, Obstacles obstacles) {
            this.worldMin = min;
            this.worldMax = max;
            this.obstacles = obstacles;
            return this;
        }

        /** What {@code getInput()} returns; default none. */
        public Builder inputs(List<ItemPosition> inputs) {
            this.inputs = inputs;
            return this;
        }

        /** The platform's parameters; default {@link Platform#defaults()}. */
        public Builder parameters(PlatformParameters parameters) {
            this.parameters = parameters;
            return this;
        }

        /** The robot's random stream; default seeded with its id. */
        public Builder random(RandomSource random) {
            this.random = random;
            return this;
        }

        /** How the robot plans; default on a thread of its own ({@link ThreadedPlanning}). */
        public Builder planning(PlanningFactory planning) {
            this.planning = planning;
            return this;
        }

        /** Where the robot's events go; default nowhere. */
        public Builder trace(TraceSink trace) {
            this.trace = trace;
            return this;
        }

        /** The shared memory's settings; default {@link DsmConfig#DEFAULT}. */
        public Builder dsmConfig(DsmConfig dsmConfig) {
            this.dsmConfig = dsmConfig;
            return this;
        }

        /** The coordination services' settings; default {@link CoordConfig#DEFAULT}. */
        public Builder coordConfig(CoordConfig coordConfig) {
            this.coordConfig = coordConfig;
            return this;
        }

        /** Who makes the controller; default {@link ControllerFactory#REACH_AVOID}. */
        public Builder controllers(ControllerFactory controllers) {
            this.controllers = controllers;
            return this;
        }

        /** The planner's settings; default {@link PlannerSettings#forPlatform}. */
        public Builder plannerSettings(PlannerSettings plannerSettings) {
            this.plannerSettings = plannerSettings;
            return this;
        }

        /** Receives one line per event worth telling (the first fix, fixes lost and back); default nowhere. */
        public Builder log(Consumer<String> log) {
            this.log = log;
            return this;
        }

        /**
         * Told, once and from any thread, why the robot cannot go on: its link or its position
         * source failed. Default nobody.
         */
        public Builder onFailure(Consumer<String> failure) {
            this.failure = failure;
            return this;
        }

        /**
         * Wires the robot; nothing runs until {@link RobotHost#start()}.
         *
         * @throws IllegalStateException if a part without a default is missing, or both a link and actuators are given
         * @throws IllegalArgumentException if the program fails as it is created
         */
        public RobotHost build() {
            if ((link == null) == (actuators == null)) {
                throw new IllegalStateException("a robot drives either a link or actuators, exactly one of them");
            }
            require(positions, "positions");
            require(transport, "transport");
            require(key, "group key");
            require(program, "program");
            require(worldMin, "world");
            require(worldMax, "world");
            return new RobotHost(this);
        }

        private static void require(Object part, String name) {
            if (part == null) {
                throw new IllegalStateException("the robot's " + name + " is not set");
            }
        }
    }
}
