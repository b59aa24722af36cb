package org.starl.runtime.program;

import java.util.List;
import org.starl.runtime.coord.Coordination;
import org.starl.runtime.dsm.SharedMemory;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.Clock;
import org.starl.runtime.trace.TraceSink;
import org.starl.runtime.vars.VariableHolder;
import org.starl.runtime.util.Lists;

/**
 * The built-ins of the StarL language (LANGUAGE.md, "Built-ins") for one robot: what a
 * compiled program calls. The same program gets a context on a real robot and in the
 * simulator and cannot tell them apart.
 *
 * <p>Time is a snapshot: during one iteration of the program loop {@link #getTime()} returns
 * the time the iteration began. All methods run on the robot's clock.
 */
public final class AppContext {
    private final int robotId;
    private final int participants;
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
     * A context for robot {@code robotId} of {@code participants}; the program's time starts now.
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
     * atomic blocks.
     *
     * @param coordination the robot's services, or null for a context without them (whose
     *                     coordination built-ins then fail with a run-time error)
     */
    public AppContext(int robotId, int participants, Clock clock, VariableHolder holder, SharedMemory shared,
                      List<ItemPosition> inputs, Obstacles obstacles, RandomSource random, TraceSink trace,
                      Coordination coordination) {
        if (robotId < 0 || robotId >= participants) {
            throw new IllegalArgumentException("robot id " + robotId + " is not in 0.." + (participants - 1));
        }
        this.robotId = robotId;
        this.participants = participants;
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
