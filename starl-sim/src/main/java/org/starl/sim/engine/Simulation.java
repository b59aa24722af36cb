package org.starl.sim.engine;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collection;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.starl.runtime.RobotHost;
import org.starl.runtime.RobotRuntime;
import org.starl.runtime.control.ControllerFactory;
import org.starl.runtime.avoid.NeighbourSource;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.geom.Workspace;
import org.starl.runtime.net.GroupKey;
import org.starl.runtime.net.TagMemo;
import org.starl.runtime.plan.DeferredPlanning;
import org.starl.runtime.plan.RrtPlanner;
import org.starl.runtime.platform.PlantModel;
import org.starl.runtime.platform.PlatformParameters;
import org.starl.runtime.position.PushedPositions;
import org.starl.runtime.program.ProgramFactory;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.Clock;
import org.starl.runtime.time.ManualClock;
import org.starl.runtime.time.WallClock;
import org.starl.runtime.trace.TraceSink;
import org.starl.runtime.vars.VariableHolder;
import org.starl.sim.scenario.Scenario;
import org.starl.runtime.trace.TraceWriter;

/**
 * One run of a scenario: real compiled StarL programs on simulated robots, with physics,
 * sensors and radio, all on one virtual clock. The world's events (physics steps, faults, the
 * stop rule) are on one queue and each robot's on a queue of its own, each ordered by time,
 * then by the order events were scheduled; {@link ConservativeWindows} runs the robots side by
 * side between the world's events on {@linkplain #useThreads as many threads as asked}, and
 * merges what crosses between them in an order of its own, so the same scenario and seed
 * always give the same run, byte for byte, whatever the number of threads.
 *
 * <p>Randomness: the run's seed gives one stream per robot, split in robot-id order, from
 * which each robot's program, planner, sensor noise, process noise and gusts get their own;
 * the radio has a stream of its own.
 *
 * <p>Its length is one concept, a run: the robots' assembly, the event loop, sensing, faults
 * and what observers read all act on the run's one clock and state; the world's physics
 * ({@link World}), contact and the radio are classes of their own.
 */
public final class Simulation {
    /** The slice of virtual time between checks for interruption and progress reports. */
    static final long SLICE_MICROS = 10_000;
    /**
     * How often a {@code stopWhen: allDone} run checks whether all is done. Two quiet checks in
     * a row end the run, so it ends at most two periods (0.5 s) after all became quiet, and
     * within a second of the last block even with a program period of 0.2 s (idle means two
     * idle iterations).
     */
    static final long ALL_DONE_CHECK_MICROS = 250_000;
    /** {@link #leaderOf} for a robot whose program does not take part in the election. */
    private static final int NO_LEADER_SEEN = -2;
    /** Modelled planning time: a fixed part and a part per tree node. */
    static final long PLANNING_BASE_MICROS = 20_000;
    static final long PLANNING_PER_NODE_MICROS = 20;
    private static final int GROUP_ID = 1;

    /** Told of the run's progress after each slice; may pace it (sleep) or stop it (interrupt). */
    public interface Observer {
        /**
         * Called after each slice of virtual time, with the run so far: the world as its step at
         * the slice's end left it, the robots' events of that instant still to run.
         */
        void afterSlice(Simulation simulation);
    }

    /** Told each line a program logs, as it logs it, on the run's thread ({@code starl sim --log}). */
    public interface LogListener {
        /** Robot {@code robot}'s program logged {@code text} at {@code tS} seconds of virtual time. */
        void logged(int robot, double tS, String text);
    }

    /** How a run ends. */
    public enum EndReason {
        UNTIL("until"), ALL_DONE("allDone"), INTERRUPTED("interrupted");

        private final String traceName;

        EndReason(String traceName) {
            this.traceName = traceName;
        }

        /** Its name in the trace's {@code end} event. */
        public String traceName() {
            return traceName;
        }
    }

    /**
     * What a run did.
     *
     * @param closestRobots the two robots that came closest (true positions after contact, at
     *                      the end of each physics step), or null if the run has fewer than two
     */
    public record Result(EndReason reason, double endS, List<RobotSummary> robots, long messagesSent,
                         long messagesDelivered, long messagesLost, ClosestRobots closestRobots) {
        /** The deepest two robots' bodies overlapped in the run, mm: 0 if they never did. */
        public double largestOverlapMm() {
            return closestRobots == null ? 0 : closestRobots.overlapMm();
        }
    }

    private final Scenario scenario;
    private final long seed;
    private final long untilMicros;
    private final TraceWriter trace;
    private final Observer observer;
    private final ControllerFactory controllers;
    /** The world's events: physics steps, faults, the stop rule. */
    private final ManualClock queue = new ManualClock();
    /** When each robot is next due: see {@link ConservativeWindows}. */
    private final long[] robotDueMicros;
    /** Which robots wrote trace or log lines in the window: see {@link RobotOutput}. */
    private final boolean[] wroteInWindow;
    private final List<Robot> robots = new ArrayList<>();
    private final World world;
    private final SimNetwork network;
    private final SensedNeighbours sensed;
    private int threads = 1;
    /** True if the run chooses, window by window, whether its robots share the threads. */
    private boolean chooseSharing;
    private final PlanningThreads planning = new PlanningThreads();
    /** Every robot's planner: the robots share what it works out about the map ({@link RrtPlanner}). */
    private final RrtPlanner sharedPlanner = new RrtPlanner();
    private LogListener logListener;
    private volatile boolean interrupted;
    private boolean allDone;
    private int quietChecks;

    /** One simulated robot: its clock, plant, runtime and what its summary counts. */
    private final class Robot {
        final Scenario.RobotSpec spec;
        /** Its own events, run apart from the other robots' within a window. */
        final ManualClock events = new ManualClock();
        final RobotClock clock;
        /** What it writes while it runs apart: trace lines (under {@link #writer}) and log lines. */
        final RobotOutput output;
        /** Its own trace writer, onto {@link #output}; null if the run has no trace. */
        final TraceWriter writer;
        final PlantModel plant;
        final CountingSink counts;
        final RandomSource sensorNoise;
        RobotHost host;
        RobotRuntime runtime;
        /** Where its sensed pose is pushed. */
        PushedPositions positions;
        /** Its program's recorded variables, or null if none is recorded. */
        VariableRecorder recorder;
        /** The names of its recorded variables, in the order asked. */
        final Set<String> recorded = new LinkedHashSet<>();
        /** The robot's world, measured as its platform measures (in the plane or in space). */
        Workspace workspace;
        boolean crashed;

        Robot(Scenario.RobotSpec spec, RandomSource random) {
            this.spec = spec;
            this.clock = new RobotClock(events, robotDueMicros, spec.id());
            this.output = new RobotOutput(spec.id(), events::nowMicros, wroteInWindow);
            this.writer = trace == null ? null : new TraceWriter(output);
            this.plant = spec.platform().newPlant(spec.parameters(), spec.start());
            TraceSink sink = writer == null ? TraceSink.NONE : writer.forRobot(spec.id());
            this.counts = new CountingSink(sink, new CountingSink.Events() {
                @Override
                public void logged(long timeMicros, String text) {
                    if (logListener != null) {
                        output.log(timeMicros, text);
                    }
                }

                @Override
                public void blockRan(long timeMicros) {
                    if (recorder != null) {
                        recorder.afterBlock(timeMicros);
                    }
                }
            });
            this.sensorNoise = random.split();
        }
    }

    /**
     * Prepares a run of {@code scenario}; nothing runs until {@link #run()}.
     *
     * @param apps     the program of each app file the scenario names
     * @param seed     the run's seed (the scenario's, or a command line's override)
     * @param untilS   when the run ends at the latest
     * @param trace    where the trace goes, or null for none
     * @param observer told after each slice, or null
     * @throws IllegalArgumentException if an app is missing or a program fails as it is created
     */
    public Simulation(Scenario scenario, Map<Path, ProgramFactory> apps, long seed, double untilS, TraceWriter trace,
                      Observer observer) {
        this(scenario, apps, seed, untilS, trace, observer, ControllerFactory.REACH_AVOID);
    }

    /** As the other constructor, with every robot's controller made by {@code controllers} (tests). */
    public Simulation(Scenario scenario, Map<Path, ProgramFactory> apps, long seed, double untilS, TraceWriter trace,
                      Observer observer, ControllerFactory controllers) {
        this.scenario = scenario;
        this.controllers = controllers;
        this.seed = seed;
        this.untilMicros = Clock.micros(untilS);
        this.trace = trace;
        this.observer = observer;
        RandomSource root = RandomSource.seeded(seed);
        int n = scenario.robots().size();
        robotDueMicros = new long[n];
        wroteInWindow = new boolean[n];
        java.util.Arrays.fill(robotDueMicros, Long.MAX_VALUE);
        PlantModel[] plants = new PlantModel[n];
        RandomSource[] processNoise = new RandomSource[n];
        RandomSource[] gusts = new RandomSource[n];
        List<RandomSource> runtimeRandom = new ArrayList<>();
        List<RandomSource> neighbourNoise = new ArrayList<>();
        for (Scenario.RobotSpec spec : scenario.robots()) {
            RandomSource random = root.split();
            Robot robot = new Robot(spec, random);
            robots.add(robot);
            plants[spec.id()] = robot.plant;
            processNoise[spec.id()] = random.split();
            gusts[spec.id()] = random.split();
            runtimeRandom.add(random.split());
            neighbourNoise.add(random.split());
        }
        world = new World(scenario, plants, processNoise, gusts, this::contact);
        Clock[] robotClocks = new Clock[n];
        for (Robot robot : robots) {
            robotClocks[robot.spec.id()] = robot.clock;
        }
        network = new SimNetwork(queue, robotClocks, RandomSource.seeded(seed ^ 0x5241444f4cL), scenario.network(),
                world);
        if (trace != null) {
            List<TraceWriter.RobotHeader> headers = new ArrayList<>();
            for (Scenario.RobotSpec spec : scenario.robots()) {
                headers.add(new TraceWriter.RobotHeader(spec.id(), spec.platform().name(), spec.parameters().qdMm(),
                        spec.parameters().dtS(), spec.parameters().radiusMm(), spec.parameters().dims()));
            }
            trace.header(scenario.name(), seed, headers);
            trace.world(scenario.world().min(), scenario.world().max(), scenario.obstacles(), scenario.waypoints());
        }
        GroupKey key = GroupKey.fromPassphrase("starl-sim:" + scenario.name());
        // One broadcast reaches every robot as the same bytes: its tag is checked once, not n - 1 times.
        TagMemo verifiedTags = new TagMemo(key, 4 * n);
        sensed = new SensedNeighbours(scenario, world);
        for (Robot robot : robots) {
            int id = robot.spec.id();
            NeighbourSource neighbours = scenario.robotAvoidance()
                    ? sensed.forRobot(id, neighbourNoise.get(id)) : NeighbourSource.NONE;
            robot.host = assemble(robot, apps, key, verifiedTags, runtimeRandom.get(id), neighbours);
            robot.runtime = robot.host.runtime();
            robot.workspace = robot.host.workspace();
        }
        if (!scenario.record().isEmpty()) {
            record(scenario.record());
        }
    }

    /**
     * Records the program variables {@code names} (StarL names) in the trace, from the start of the
     * run: each robot whose program has the variable writes its value at time 0, then after each
     * block's effect that changed it, as a {@code var} event. Call before {@link #run()}; the
     * scenario's {@code record} is already applied. A name need only be a variable of one of the
     * run's programs (a scenario may run several).
     *
     * @throws UnknownVariableException if a name is a variable of none of the programs, or a shared one
     */
    public void record(Collection<String> names) {
        Map<Path, Map<String, ProgramVariables.Variable>> byProgram = new LinkedHashMap<>();
        for (Robot robot : robots) {
            byProgram.computeIfAbsent(robot.spec.app(), app -> ProgramVariables.variables(robot.runtime.program()));
        }
        for (String name : names) {
            boolean found = false;
            for (Map<String, ProgramVariables.Variable> variables : byProgram.values()) {
                ProgramVariables.Variable variable = variables.get(name);
                found |= variable != null && !variable.shared();
            }
            if (!found) {
                throw new UnknownVariableException(unknown(name, byProgram));
            }
        }
        for (Robot robot : robots) {
            Map<String, ProgramVariables.Variable> variables = ProgramVariables.variables(robot.runtime.program());
            List<ProgramVariables.Variable> chosen = new ArrayList<>();
            robot.recorded.addAll(names);
            for (String name : robot.recorded) {
                ProgramVariables.Variable variable = variables.get(name);
                if (variable != null && !variable.shared()) {
                    chosen.add(variable);
                }
            }
            robot.recorder = robot.writer == null || chosen.isEmpty() ? null
                    : new VariableRecorder(robot.spec.id(), robot.writer, chosen);
        }
    }

    /** Why {@code name} cannot be recorded: the variables each program has, and the shared ones apart. */
    private static String unknown(String name, Map<Path, Map<String, ProgramVariables.Variable>> byProgram) {
        StringBuilder why = new StringBuilder("'" + name + "' is ");
        boolean shared = false;
        for (Map<String, ProgramVariables.Variable> variables : byProgram.values()) {
            shared |= variables.containsKey(name);
        }
        why.append(shared ? "a shared variable, whose changes the trace has as shared events already; "
                : "not a variable of " + (byProgram.size() == 1 ? "the program" : "any of the programs") + "; ");
        boolean first = true;
        for (Map.Entry<Path, Map<String, ProgramVariables.Variable>> program : byProgram.entrySet()) {
            List<String> own = new ArrayList<>();
            for (ProgramVariables.Variable variable : program.getValue().values()) {
                if (!variable.shared()) {
                    own.add(variable.name());
                }
            }
            why.append(first ? "" : "; ").append(program.getKey().getFileName()).append(" has ")
                    .append(own.isEmpty() ? "no variables to record" : String.join(", ", own));
            first = false;
        }
        return why.toString();
    }

    private RobotHost assemble(Robot robot, Map<Path, ProgramFactory> apps, GroupKey key, TagMemo verifiedTags,
                               RandomSource random, NeighbourSource neighbours) {
        Scenario.RobotSpec spec = robot.spec;
        ProgramFactory factory = apps.get(spec.app());
        if (factory == null) {
            throw new IllegalArgumentException("no program was loaded for " + spec.app());
        }
        Scenario.Bounds bounds = scenario.world();
        robot.positions = new PushedPositions(neighbours);
        return RobotHost.builder(spec.id(), scenario.robots().size(), spec.platform(), robot.clock)
                .parameters(spec.parameters())
                .actuators(robot.plant.actuators())
                .positions(robot.positions)
                .transport(network.endpoint(spec.id()))
                .group(GROUP_ID, key)
                .verifiedTags(verifiedTags)
                .planning((clock, planner) -> new DeferredPlanning(clock, planner, PLANNING_BASE_MICROS,
                        PLANNING_PER_NODE_MICROS, planning, sharedPlanner))
                .random(random)
                .program(factory)
                .world(bounds.min(), bounds.max(), scenario.obstacles())
                .inputs(scenario.waypoints())
                .trace(robot.counts)
                .controllers(controllers)
                .build();
    }

    /**
     * Runs the robots on {@code count} threads (the calling thread among them; 1, the default,
     * runs everything on it). The run, and its trace, are the same whatever the count. Call it
     * before {@link #run()}.
     *
     * @throws IllegalArgumentException if {@code count} is below 1
     */
    public void useThreads(int count) {
        if (count < 1) {
            throw new IllegalArgumentException("threads must be at least 1, was " + count);
        }
        this.threads = count;
        this.chooseSharing = false;
    }

    /**
     * Runs the robots on one thread or on {@code count}, whichever the run finds faster as it goes
     * ({@link ThreadChoice}): the default of {@code starl sim}. The run, and its trace, are the same
     * whatever it chooses. Call it before {@link #run()}.
     *
     * @throws IllegalArgumentException if {@code count} is below 1
     */
    public void useThreadsAsFast(int count) {
        useThreads(count);
        this.chooseSharing = count > 1;
    }

    /** Runs to {@code until}, to all done, or until interrupted; writes the trace's last line. */
    public Result run() {
        try (RobotWorkers workers = new RobotWorkers(threads)) {
            planning.start(workers);
            return run(workers);
        } finally {
            planning.close();
        }
    }

    private Result run(RobotWorkers workers) {
        schedule(workers);
        ManualClock[] robotEvents = new ManualClock[robots.size()];
        RobotOutput[] outputs = new RobotOutput[robots.size()];
        for (Robot robot : robots) {
            robotEvents[robot.spec.id()] = robot.events;
            outputs[robot.spec.id()] = robot.output;
        }
        network.holdSends();
        ConservativeWindows windows = new ConservativeWindows(queue, robotEvents, robotDueMicros,
                network.shortestDelayMicros(),
                workers, () -> {
                    // Each robot's deliveries are queued on its own clock: side by side while the robots are.
                    network.releaseHeldSends(workers.alone() ? null : workers::forEachRobot);
                    RobotOutput.merge(outputs, wroteInWindow, trace, (robot, timeMicros, text) -> {
                        if (logListener != null) {
                            logListener.logged(robot, Clock.seconds(timeMicros), text);
                        }
                    });
                });
        if (chooseSharing) {
            windows.choose(new ThreadChoice(workers, WallClock::monotonicNanos));
        }
        EndReason reason = EndReason.UNTIL;
        for (long t = SLICE_MICROS; ; t += SLICE_MICROS) {
            // The robots' events at the slice's end go with the next slice's first window (or, at the
            // run's end, below): the observer sees the world as its step at that instant left it.
            windows.advanceToWorldAt(Math.min(t, untilMicros));
            if (observer != null) {
                observer.afterSlice(this);
            }
            if (interrupted) {
                reason = EndReason.INTERRUPTED;
                break;
            }
            if (allDone) {
                reason = EndReason.ALL_DONE;
                break;
            }
            if (t >= untilMicros) {
                break;
            }
        }
        windows.advanceTo(queue.nowMicros());
        if (trace != null) {
            trace.end(queue.nowMicros(), reason.traceName());
        }
        return result(reason);
    }

    private void schedule(RobotWorkers workers) {
        queue.schedulePeriodic(World.STEP_MICROS, World.STEP_MICROS, () -> {
            world.step(queue.nowMicros(), workers);
            if (scenario.robotAvoidance()) {
                sensed.refresh(queue.nowMicros());
            }
        });
        for (Robot robot : robots) {
            long sensorPeriod = robot.spec.parameters().sensorPeriodMicros();
            robot.clock.schedulePeriodic(0, sensorPeriod, () -> sense(robot));
            // Every program starts at time 0, after the first position fix, in robot-id order; its
            // recorded variables are written as they are before its first block.
            if (robot.recorder != null) {
                VariableRecorder recorder = robot.recorder;
                robot.clock.schedule(0, () -> recorder.initial(robot.events.nowMicros()));
            }
            robot.clock.schedule(0, robot.host::start);
        }
        for (Scenario.FaultSpec fault : scenario.faults()) {
            if (fault instanceof Scenario.Crash crash) {
                queue.schedule(Clock.micros(crash.atS()), () -> crash(crash.robot()));
            } else if (fault instanceof Scenario.Partition partition) {
                queue.schedule(Clock.micros(partition.atS()), () -> {
                    network.partition(partition.groups());
                    if (trace != null) {
                        trace.fault(queue.nowMicros(), "partition", partition.groups());
                    }
                });
                queue.schedule(Clock.micros(partition.untilS()), () -> {
                    network.heal();
                    if (trace != null) {
                        trace.fault(queue.nowMicros(), "heal", partition.groups());
                    }
                });
            }
        }
        if (scenario.stopWhen() == Scenario.StopWhen.ALL_DONE) {
            queue.schedulePeriodic(ALL_DONE_CHECK_MICROS, ALL_DONE_CHECK_MICROS, this::checkAllDone);
        }
    }

    private void sense(Robot robot) {
        Pose pose = world.pose(robot.spec.id());
        double sigma = scenario.environment().positionNoiseMm();
        ItemPosition p = pose.position();
        if (sigma > 0) {
            p = new ItemPosition(p.x() + sigma * robot.sensorNoise.nextGaussian(),
                    p.y() + sigma * robot.sensorNoise.nextGaussian(),
                    robot.spec.parameters().dims() == 3 ? p.z() + sigma * robot.sensorNoise.nextGaussian() : p.z());
        }
        robot.positions.push(p, pose.yawRad());
    }

    private void crash(int id) {
        Robot robot = robots.get(id);
        if (robot.crashed) {
            return;
        }
        robot.crashed = true;
        robot.clock.crash();
        network.silence(id);
        world.freeze(id);
        if (trace != null) {
            trace.fault(queue.nowMicros(), "crash", id);
        }
    }

    /** Moving faster than 1 mm/s, unless done and within q_d of its target (an aircraft keeping station in wind). */
    private boolean moving(Robot robot) {
        if (!world.moving(robot.spec.id())) {
            return false;
        }
        VariableHolder holder = robot.runtime.holder();
        PlatformParameters parameters = robot.spec.parameters();
        boolean keptAtTarget = holder.flags().done() && holder.hasPosition()
                && robot.workspace.distance(holder.currentPos(), holder.targetPos()) <= parameters.qdMm();
        return !keptAtTarget;
    }

    private void contact(int robot, String with) {
        if (trace != null) {
            trace.contact(queue.nowMicros(), robot, with);
        }
    }

    /**
     * Every live program idle and no controller active, nothing moving (but an aircraft kept
     * at the target it is done with), no update in flight, all replicas equal, no live program
     * waiting on the group (a decision, a barrier, a lock, the election) and every live program
     * given the same leader, a live one — at two checks in a row.
     */
    private void checkAllDone() {
        boolean quiet = network.updatesInFlight() == 0;
        Map<String, Object> reference = null;
        int agreedLeader = NO_LEADER_SEEN;
        for (Robot robot : robots) {
            if (robot.crashed) {
                continue;
            }
            boolean programIdle = robot.runtime.executor().isStopped() || robot.runtime.executor().idleIterations() >= 2;
            // A controller still attempting progress (planning, taking off) is not done either.
            if (!programIdle || robot.runtime.holder().flags().active() || moving(robot) || waitsOnGroup(robot)) {
                quiet = false;
                break;
            }
            int leader = leaderOf(robot);
            if (leader != NO_LEADER_SEEN) {
                if (agreedLeader != NO_LEADER_SEEN && leader != agreedLeader) {
                    quiet = false;
                    break;
                }
                agreedLeader = leader;
            }
            Map<String, Object> view = robot.runtime.shared().view();
            if (reference == null) {
                reference = view;
            } else if (!reference.equals(view)) {
                quiet = false;
                break;
            }
        }
        // All agree on a crashed leader: its suspicion is still to come, and a new leader with it.
        if (agreedLeader >= 0 && robots.get(agreedLeader).crashed) {
            quiet = false;
        }
        quietChecks = quiet ? quietChecks + 1 : 0;
        allDone = quietChecks >= 2;
    }

    /** A running program that still waits for the coordination services (semantics §5). */
    private boolean waitsOnGroup(Robot robot) {
        return !robot.runtime.executor().isStopped() && robot.runtime.coordination().pendingWork().any();
    }

    /** The leader a running program that coordinates would be given now, else {@link #NO_LEADER_SEEN}. */
    private int leaderOf(Robot robot) {
        if (robot.runtime.executor().isStopped() || !robot.runtime.coordination().running()) {
            return NO_LEADER_SEEN;
        }
        return robot.runtime.coordination().election().peekLeader();
    }

    /** Tells {@code listener} every line a program logs from now on, as it logs it (null: nobody). */
    public void onLog(LogListener listener) {
        this.logListener = listener;
    }

    /** Asks the run to stop at the end of the current slice; safe from any thread (Ctrl-C). */
    public void interrupt() {
        interrupted = true;
    }

    /** Virtual time now, seconds. */
    public double nowS() {
        return Clock.seconds(queue.nowMicros());
    }

    /** The scenario being run. */
    public Scenario scenario() {
        return scenario;
    }

    /** The seed of this run. */
    public long seed() {
        return seed;
    }

    /** How many robots the run has; their ids are 0 to this minus one. */
    public int robotCount() {
        return robots.size();
    }

    /**
     * What robot {@code id} is and knows now, for a viewer: read-only, and to be called on the
     * run's thread (from an {@link Observer}), since the run's state is not thread-safe.
     */
    public RobotState robotState(int id) {
        Robot robot = robots.get(id);
        RobotRuntime runtime = robot.runtime;
        boolean called = runtime.holder().reachAvoidCalls() > 0;
        return new RobotState(id, robot.spec.platform().name(), robot.spec.parameters().dims(),
                robot.spec.parameters().radiusMm(), world.pose(id), runtime.holder().flags(),
                called ? runtime.holder().targetPos() : null, robot.counts.lastPlan, robot.crashed,
                network.radioOn(id), ProgramVariables.of(runtime.program()), runtime.shared().view());
    }

    /**
     * The names of robot {@code id}'s variables that {@link #variable} reads: its program's own
     * variables (StarL names), each {@code sharedmw} by its name and each {@code sharedsw} slot
     * as {@code name[slot]}.
     */
    public Set<String> variableNames(int id) {
        RobotRuntime runtime = robots.get(id).runtime;
        Set<String> names = new LinkedHashSet<>();
        for (ProgramVariables.Variable variable : ProgramVariables.variables(runtime.program()).values()) {
            if (!variable.shared()) {
                names.add(variable.name());
            }
        }
        names.addAll(runtime.shared().view().keySet());
        return names;
    }

    /**
     * Robot {@code id}'s value of the variable {@code name} (one of {@link #variableNames}) now,
     * as the trace writes values (an Int a {@code Long}, an enum value its StarL name ...); null
     * if the robot has no such variable. As {@link #robotState}: on the run's thread, or after
     * {@link #run()} returned.
     */
    public Object variable(int id, String name) {
        RobotRuntime runtime = robots.get(id).runtime;
        ProgramVariables.Variable own = ProgramVariables.variables(runtime.program()).get(name);
        if (own != null && !own.shared()) {
            return own.traceValue();
        }
        return runtime.shared().view().get(name);
    }

    /** Robot {@code id}'s true pose now; as {@link #robotState}, on the run's thread. */
    public Pose pose(int id) {
        return world.pose(id);
    }

    /**
     * Turns robot {@code id}'s radio off or back on (as StarL's simulator let its user do):
     * while off, every datagram it sends or is sent is lost. The one way a viewer acts on a
     * run besides pacing it; call it on the run's thread (from an {@link Observer}).
     */
    public void setRadio(int id, boolean on) {
        network.radio(id, on);
    }

    /** Messages sent so far. */
    public long messagesSent() {
        return network.sent();
    }

    private Result result(EndReason reason) {
        List<RobotSummary> summaries = new ArrayList<>();
        for (Robot robot : robots) {
            summaries.add(new RobotSummary(robot.spec.id(), robot.spec.platform().name(), robot.counts.calls,
                    robot.counts.done, robot.counts.failed, robot.counts.gaveUp, world.travelledMm(robot.spec.id()),
                    robot.crashed, robot.runtime.executor().stopReason()));
        }
        return new Result(reason, nowS(), summaries, network.sent(), network.delivered(), network.lost(),
                world.closestRobots());
    }
}
