package org.starl.runtime.testplants;

import org.starl.runtime.avoid.NeighbourSource;
import org.starl.runtime.control.ReachAvoidController;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.geom.Workspace;
import org.starl.runtime.plan.DeferredPlanning;
import org.starl.runtime.plan.PlannerSettings;
import org.starl.runtime.platform.Disturbance;
import org.starl.runtime.platform.Platform;
import org.starl.runtime.platform.PlantModel;
import org.starl.runtime.platform.PlatformParameters;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.ManualClock;
import org.starl.runtime.vars.VariableHolder;

/**
 * One robot in closed loop on a manual clock: plant physics every 10 ms, a position fix every
 * sensor period, the reach-avoid controller with deferred planning. In the style of WPILib's
 * simulation tests: run for a while, then assert on what happened.
 */
public final class ClosedLoop {
    public static final long PHYSICS_STEP_MICROS = 10_000;
    public static final Workspace WORLD = new Workspace(ItemPosition.ORIGIN, new ItemPosition(5000, 3000, 3000), 2);

    public final ManualClock clock = new ManualClock();
    public final FlagRecorder recorder = new FlagRecorder();
    public final VariableHolder holder = new VariableHolder(clock, recorder);
    public final PlantModel plant;
    public final PlatformParameters parameters;
    public final ReachAvoidController controller;
    private final VariableHolder.ProgramPort program = holder.claimProgramPort();
    private Disturbance wind = Disturbance.NONE;

    public ClosedLoop(Platform platform, Pose start, long seed) {
        this(platform, start, seed, NeighbourSource.NONE);
    }

    /** A loop whose robot (id 1) senses the robots {@code neighbours} tells of. */
    public ClosedLoop(Platform platform, Pose start, long seed, NeighbourSource neighbours) {
        parameters = platform.defaults();
        plant = platform.newPlant(parameters, start);
        RandomSource random = RandomSource.seeded(seed);
        DeferredPlanning planning = new DeferredPlanning(clock, random.split(), 5_000, 10);
        controller = new ReachAvoidController(clock, holder, platform, parameters, WORLD,
                platform.newTracker(parameters, plant.actuators()), planning, PlannerSettings.DEFAULT, recorder,
                2 * parameters.radiusMm() + parameters.qdMm(), 1, neighbours);
        VariableHolder.PositionPort sensor = holder.claimPositionPort();
        clock.schedulePeriodic(0, PHYSICS_STEP_MICROS, () -> plant.step(PHYSICS_STEP_MICROS / 1e6, wind, random));
        clock.schedulePeriodic(0, parameters.sensorPeriodMicros(),
                () -> sensor.record(plant.pose().position(), plant.pose().yawRad()));
        controller.start();
        clock.advanceBy(1);
    }

    public void wind(Disturbance newWind) {
        wind = newWind;
    }

    public void doReachAvoid(ItemPosition target, Obstacles unsafe) {
        clock.execute(() -> program.doReachAvoid(target, unsafe));
    }

    public void runFor(double seconds) {
        clock.advanceBy((long) (seconds * 1e6));
    }
}
