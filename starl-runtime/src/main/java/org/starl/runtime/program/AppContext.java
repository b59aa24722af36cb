package org.starl.runtime.program;

import java.util.List;
import org.starl.runtime.coord.Coordination;
import org.starl.runtime.dsm.SharedMemory;
import org.starl.runtime.error.StarlRuntimeError;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.Clock;
import org.starl.runtime.trace.TraceSink;
import org.starl.runtime.vars.VariableHolder;
import org.starl.runtime.util.Lists;

/**
 * The built-ins of the StarL language (docs/language.md, "Built-ins") for one robot: what a
 * compiled program calls. The same program gets a context on a real robot and in the
 * simulator and cannot tell them apart.
 *
 * <p>Time is a snapshot: during one iteration of the program loop {@link #getTime()} returns
 * the time the iteration began. All methods run on the robot's clock.
 */
public final class AppContext {
    /** What {@code platform()} returns in a context made without a platform (tests, tools). */
    public static final String NO_PLATFORM = "";

    private final int robotId;
    private final int participants;
    private final String platform;
    private final int dims;
    private final Clock clock;
    private final VariableHolder holder;
    private final VariableHolder.ProgramPort motion;
    private final SharedMemory shared;
    private final List<ItemPosition> inputs;
    private final Obstacles obstacles;
    private final RandomSource random;
    private final TraceSink trace;
    private final Coordination coordination;
    private final long startMicros;
    private long iterationMicros;

    /**
     * A context for robot {@code robotId} of {@code participants} on no named platform
     * ({@code platform()} is {@value #NO_PLATFORM}), measuring in the plane as a ground robot
     * does; the program's time starts now.
     *
     * @param holder    the robot's variable holder; the context claims its program port
     * @param inputs    the scenario's input way-points for this app ({@code getInput()})
     * @param obstacles the unsafe set known to this robot ({@code getObstacles()})
     * @param random    the program's own random source ({@code random()})
     */
    public AppContext(int robotId, int participants, Clock clock, VariableHolder holder, SharedMemory shared,
                      List<ItemPosition> inputs, Obstacles obstacles, RandomSource random, TraceSink trace) {
        this(robotId, participants, clock, holder, shared, inputs, obstacles, random, trace, null);
    }

    /**
     * A context with the coordination services behind {@code leader()}, {@code barrier(k)} and
     * atomic blocks, on no named platform and measuring in the plane.
     *
     * @param coordination the robot's services, or null for a context without them (whose
     *                     coordination built-ins then fail with a run-time error)
     */
    public AppContext(int robotId, int participants, Clock clock, VariableHolder holder, SharedMemory shared,
                      List<ItemPosition> inputs, Obstacles obstacles, RandomSource random, TraceSink trace,
                      Coordination coordination) {
        this(robotId, participants, NO_PLATFORM, 2, clock, holder, shared, inputs, obstacles, random, trace,
                coordination);
    }

    /**
     * A context for a robot of a named platform: what {@code RobotRuntime} builds.
     *
     * @param platform     the platform's name as scenarios use it ({@code Platform.name()}), {@code platform()}
     * @param dims         how the robot measures distances: 2 in the plane (ground robots), 3 in space
     *                     (aircraft); {@code within(p, U, d)} measures so
     * @param coordination the robot's services, or null for a context without them
     */
    public AppContext(int robotId, int participants, String platform, int dims, Clock clock, VariableHolder holder,
                      SharedMemory shared, List<ItemPosition> inputs, Obstacles obstacles, RandomSource random,
                      TraceSink trace, Coordination coordination) {
        if (robotId < 0 || robotId >= participants) {
            throw new IllegalArgumentException("robot id " + robotId + " is not in 0.." + (participants - 1));
        }
        if (platform == null) {
            throw new IllegalArgumentException("the platform name is null; a context without one uses NO_PLATFORM");
        }
        if (dims != 2 && dims != 3) {
            throw new IllegalArgumentException("a robot measures in 2 or 3 dimensions, not " + dims);
        }
        this.robotId = robotId;
        this.participants = participants;
        this.platform = platform;
        this.dims = dims;
        this.clock = clock;
        this.holder = holder;
        this.motion = holder.claimProgramPort();
        this.shared = shared;
        this.inputs = Lists.copyOf(inputs);
        this.obstacles = obstacles;
        this.random = random;
        this.trace = trace;
        this.coordination = coordination;
        this.startMicros = clock.nowMicros();
        this.iterationMicros = startMicros;
    }

    /** Freezes {@link #getTime()} at the start of an iteration of the program loop. */
    void beginIteration() {
        iterationMicros = clock.nowMicros();
    }

    /** {@code getId()}: this robot's id, 0 .. numBots()-1. */
    public long getId() {
        return robotId;
    }

    /** {@code numBots()}: the number of participants. */
    public long numBots() {
        return participants;
    }

    /** {@code getTime()}: seconds since the program started (virtual time in simulation). */
    public double getTime() {
        return Clock.seconds(iterationMicros - startMicros);
    }

    /** {@code platform()}: the name of the platform this robot runs on, e.g. {@code irobot-create}. */
    public String platform() {
        return platform;
    }

    /** How this robot measures distances: 2 in the plane, 3 in space. */
    public int dims() {
        return dims;
    }

    /** {@code getPos()}: the last recorded position, {@code currentPos}. */
    public ItemPosition getPos() {
        return holder.currentPos();
    }

    /** {@code getInput()}: the input way-points, unmodifiable. */
    public List<ItemPosition> getInput() {
        return inputs;
    }

    /** {@code getObstacles()}: the unsafe set known to this robot. */
    public Obstacles getObstacles() {
        return obstacles;
    }

    /** {@code doReachAvoid(p, U)}: reach {@code target} avoiding {@code unsafe}. */
    public void doReachAvoid(ItemPosition target, Obstacles unsafe) {
        motion.doReachAvoid(target, unsafe);
    }

    /** {@code doReachAvoid(p, 0)}: reach {@code target} with nothing to avoid. */
    public void doReachAvoid(ItemPosition target) {
        motion.doReachAvoid(target, Obstacles.NONE);
    }

    /** The flag {@code active}. */
    public boolean active() {
        return holder.flags().active();
    }

    /** The flag {@code done}. */
    public boolean done() {
        return holder.flags().done();
    }

    /** The flag {@code failed}. */
    public boolean failed() {
        return holder.flags().failed();
    }

    /**
     * The flag {@code blocked}: the controller gave the last call up because the robot made no
     * progress; cleared by the next {@code doReachAvoid}.
     */
    public boolean blocked() {
        return holder.blocked();
    }

    /**
     * {@code within(p, U, d)}: true if the distance from {@code p} to {@code unsafe}, measured
     * as this robot measures (in the plane or in space), is at most {@code distanceMm}; false
     * for the empty set.
     *
     * @throws StarlRuntimeError if {@code distanceMm} is not a finite number
     */
    public boolean within(ItemPosition p, Obstacles unsafe, double distanceMm) {
        if (!Double.isFinite(distanceMm)) {
            throw new StarlRuntimeError("within(p, U, d): the distance d must be a finite number, not "
                    + Builtins.str(distanceMm));
        }
        return !unsafe.isEmpty() && unsafe.distanceMm(p, dims) <= distanceMm;
    }

    /** {@code random()}: uniform in [0, 1), from this robot's seeded source. */
    public double random() {
        return random.nextDouble();
    }

    /** {@code log(s)}: a line in the robot's log and trace. */
    public void log(String text) {
        trace.log(clock.nowMicros(), text);
    }

    /** The shared variables of this robot's group: where a program declares its {@code sharedsw}/{@code sharedmw}. */
    public SharedMemory shared() {
        return shared;
    }

    /** This robot's id as a Java int (for runtime code; programs use {@link #getId()}). */
    public int robotId() {
        return robotId;
    }

    /** {@code leader()}: the elected leader's id, or -1 while this robot does not know it. */
    public long leader() {
        return services().election().leader();
    }

    /** {@code barrier(k)}: records that this robot reached barrier k; true once every live participant has. */
    public boolean barrier(long k) {
        if (k < 1 || k > Integer.MAX_VALUE) {
            throw new StarlRuntimeError("barrier(" + k + "): the barrier number must be in 1.." + Integer.MAX_VALUE);
        }
        return services().barriers().barrier(k);
    }

    /** {@code propose(k, v)}: proposes {@code value} for consensus key {@code key}; later proposals for the key are ignored. */
    public void propose(long key, long value) {
        services().consensus().propose(key, value);
    }

    /** {@code decided(k)}: true once this robot knows the value decided for key {@code key}. */
    public boolean decided(long key) {
        return services().consensus().decided(key);
    }

    /** {@code decision(k)}: the value decided for key {@code key}; a run-time error before {@code decided(k)}. */
    public long decision(long key) {
        if (!services().consensus().decided(key)) {
            throw new StarlRuntimeError("decision(" + key + ") before decided(" + key + ")");
        }
        return services().consensus().decision(key);
    }

    /** The coordination services, or null if this context has none. */
    public Coordination coordination() {
        return coordination;
    }

    private Coordination services() {
        if (coordination == null) {
            throw new StarlRuntimeError("this robot runs without the coordination services");
        }
        return coordination;
    }
}
