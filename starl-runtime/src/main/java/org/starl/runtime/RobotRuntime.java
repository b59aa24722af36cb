package org.starl.runtime;

import java.util.List;
import org.starl.runtime.avoid.NeighbourSource;
import org.starl.runtime.control.Controller;
import org.starl.runtime.control.ControllerFactory;
import org.starl.runtime.coord.CoordConfig;
import org.starl.runtime.coord.Coordination;
import org.starl.runtime.dsm.DsmConfig;
import org.starl.runtime.dsm.SharedMemory;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.Workspace;
import org.starl.runtime.net.MessageChannel;
import org.starl.runtime.plan.PlannerSettings;
import org.starl.runtime.plan.PlanningService;
import org.starl.runtime.platform.Actuators;
import org.starl.runtime.platform.Platform;
import org.starl.runtime.platform.PlatformParameters;
import org.starl.runtime.program.AppContext;
import org.starl.runtime.program.ProgramExecutor;
import org.starl.runtime.program.ProgramFactory;
import org.starl.runtime.program.StarlProgram;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.Clock;
import org.starl.runtime.trace.TraceSink;
import org.starl.runtime.vars.VariableHolder;

/**
 * One robot's StarL stack, wired the same way on hardware and in the simulator: variable
 * holder, shared memory, the coordination services, the program and its executor, the
 * reach-avoid controller. The coordination services send heartbeats only for programs that use
 * them ({@link StarlProgram#usesCoordination()} or an atomic block). What
 * differs — clock, message channel, planning service, actuators (driver or plant model),
 * who records positions — is handed in, by {@link RobotHost}, the one place a robot is wired.
 *
 * <p>If the program stops with a run-time error, the controller brings the robot to a safe
 * stop (the tracker holds, {@code active} is cleared); the shared memory keeps answering
 * peers, so the group still sees this robot's last values.
 */
public final class RobotRuntime {
    private final VariableHolder holder;
    private final VariableHolder.PositionPort positionPort;
    private final SharedMemory shared;
    private final Coordination coordination;
    private final boolean coordinating;
    private final StarlProgram program;
    private final ProgramExecutor executor;
    private final Controller controller;

    /**
     * What a robot is made of, as {@link RobotHost} gathers it. Random streams are split from
     * {@code random} in a fixed order.
     *
     * @param neighbours where the robot senses the robots around it, to keep out of their way
     *                   ({@link NeighbourSource#NONE}: it does not avoid them)
     */
    record Parts(int robotId, int participants, Clock clock, MessageChannel channel, Platform platform,
                        PlatformParameters parameters, Workspace workspace, Actuators actuators,
                        PlanningService planning, ProgramFactory programFactory, List<ItemPosition> inputs,
                        Obstacles obstacles, RandomSource random, TraceSink trace, DsmConfig dsmConfig,
                        PlannerSettings plannerSettings, ControllerFactory controllers, CoordConfig coordConfig,
                        NeighbourSource neighbours) {
    }

    /** Wires the robot; nothing runs until {@link #start()}. {@link RobotHost} is the one caller. */
    RobotRuntime(Parts parts) {
        RandomSource choice = parts.random().split();
        RandomSource appRandom = parts.random().split();
        RandomSource dsmRandom = parts.random().split();
        holder = new VariableHolder(parts.clock(), parts.trace());
        positionPort = holder.claimPositionPort();
        shared = new SharedMemory(parts.channel(), parts.participants(), parts.clock(), dsmRandom, parts.trace(),
                parts.dsmConfig());
        coordination = new Coordination(parts.channel(), parts.participants(), parts.clock(), shared,
                parts.coordConfig());
        AppContext ctx = new AppContext(parts.robotId(), parts.participants(), parts.platform().name(),
                parts.parameters().dims(), parts.clock(), holder, shared, parts.inputs(), parts.obstacles(), appRandom,
                parts.trace(), coordination);
        program = parts.programFactory().create(ctx);

        PlatformParameters parameters = parts.parameters();
        executor = new ProgramExecutor(program, ctx, parts.clock(), shared, choice, parts.trace(),
                parameters.programPeriodMicros());
        coordinating = executor.hasAtomicBlocks() || program.usesCoordination();
        controller = parts.controllers().create(new ControllerFactory.Parts(parts.robotId(), parts.clock(), holder,
                parts.platform(), parameters, parts.workspace(),
                parts.platform().newTracker(parameters, parts.actuators()), parts.planning(), parts.plannerSettings(),
                parts.trace(), parts.neighbours()));
        executor.onStopped(reason -> controller.halt());
    }

    /** Starts the shared memory, the controller and the program loop. */
    public void start() {
        shared.start();
        if (coordinating) {
            coordination.start();
        }
        controller.start();
        executor.start();
    }

    /**
     * Stops everything for good, because the robot is stopped ({@code reason}, as the trace's
     * {@code stopped} event records it): the robot holds position and sends nothing more.
     */
    public void shutDown(String reason) {
        executor.stopRobot(reason);
        controller.halt();
        coordination.stop();
        shared.stop();
    }

    /** Position fixes stopped coming (the feed went stale): the controller holds the robot and clears {@code active}. */
    public void positionLost() {
        controller.positionLost();
    }

    /** Position fixes are back. */
    public void positionRegained() {
        controller.positionRegained();
    }

    /** Where the position sensor (motion capture, or the simulator's) records fixes. */
    public VariableHolder.PositionPort positionPort() {
        return positionPort;
    }

    /** The control variables. */
    public VariableHolder holder() {
        return holder;
    }

    /** The shared variables. */
    public SharedMemory shared() {
        return shared;
    }

    /** The coordination services (started only if the program uses them). */
    public Coordination coordination() {
        return coordination;
    }

    /** The program loop. */
    public ProgramExecutor executor() {
        return executor;
    }

    /** The program. */
    public StarlProgram program() {
        return program;
    }
}
