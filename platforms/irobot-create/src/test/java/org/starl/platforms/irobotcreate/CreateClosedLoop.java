package org.starl.platforms.irobotcreate;

import org.starl.runtime.testplants.FlagRecorder;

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
 * One Create in closed loop with the runtime's reach-avoid controller on a manual clock, in
 * the shape of starl-runtime's test harness: plant physics every 10 ms, a position fix every
 * sensor period, deferred planning. Optionally a noisy plant (the planner still simulates
 * the platform's noise-free one).
 */
final class CreateClosedLoop {
    static final long PHYSICS_STEP_MICROS = 10_000;
    static final Workspace WORLD = new Workspace(ItemPosition.ORIGIN, new ItemPosition(5000, 3000, 3000), 2);

    final ManualClock clock = new ManualClock();
    final FlagRecorder recorder = new FlagRecorder();
    final VariableHolder holder = new VariableHolder(clock, recorder);
    final PlantModel plant;
    final PlatformParameters parameters;
    final ReachAvoidController controller;
    private final VariableHolder.ProgramPort program = holder.claimProgramPort();

    CreateClosedLoop(Platform platform, PlantModel plant, long seed) {
        this.parameters = platform.defaults();
        this.plant = plant;
        RandomSource random = RandomSource.seeded(seed);
        DeferredPlanning planning = new DeferredPlanning(clock, random.split(), 5_000, 10);
        controller = new ReachAvoidController(clock, holder, platform, parameters, WORLD,
                platform.newTracker(parameters, plant.actuators()), planning, PlannerSettings.forPlatform(platform), recorder,
                2 * parameters.radiusMm() + parameters.qdMm());
        VariableHolder.PositionPort sensor = holder.claimPositionPort();
        RandomSource noise = random.split();
        clock.schedulePeriodic(0, PHYSICS_STEP_MICROS, () -> plant.step(PHYSICS_STEP_MICROS / 1e6, Disturbance.NONE, noise));
        clock.schedulePeriodic(0, parameters.sensorPeriodMicros(),
                () -> sensor.record(plant.pose().position(), plant.pose().yawRad()));
        controller.start();
        clock.advanceBy(1);
    }

    CreateClosedLoop(Platform platform, Pose start, long seed) {
        this(platform, platform.newPlant(platform.defaults(), start), seed);
    }

    void doReachAvoid(ItemPosition target, Obstacles unsafe) {
        clock.execute(() -> program.doReachAvoid(target, unsafe));
    }

    void runFor(double seconds) {
        clock.advanceBy((long) (seconds * 1e6));
    }

    /** Runs until {@code done} or {@code failed} is set, or the time is up; returns the seconds it took. */
    double runUntilDoneOrFailed(double limitS) {
        long start = clock.nowMicros();
        long limit = start + (long) (limitS * 1e6);
        while (clock.nowMicros() < limit && !holder.flags().done() && !holder.flags().failed()) {
            clock.advanceBy(PHYSICS_STEP_MICROS);
        }
        return (clock.nowMicros() - start) / 1e6;
    }
}
