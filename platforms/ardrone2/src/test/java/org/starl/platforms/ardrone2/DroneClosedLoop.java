package org.starl.platforms.ardrone2;

import org.starl.runtime.testplants.FlagRecorder;
import org.starl.runtime.control.ReachAvoidController;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.geom.Workspace;
import org.starl.runtime.plan.DeferredPlanning;
import org.starl.runtime.plan.PlannerSettings;
import org.starl.runtime.platform.Platform;
import org.starl.runtime.platform.PlatformParameters;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.ManualClock;
import org.starl.runtime.vars.VariableHolder;

/**
 * One drone in closed loop on a manual clock, in the shape of starl-runtime's test
 * {@code ClosedLoop}: plant physics every 10 ms in the wind of a {@link GustWind}, a position
 * fix every sensor period, the runtime's reach-avoid controller with deferred planning.
 */
final class DroneClosedLoop {
    static final long PHYSICS_STEP_MICROS = 10_000;
    /** The paper's world, 5000 × 3000 × 3000 mm. */
    static final Workspace WORLD = new Workspace(ItemPosition.ORIGIN, new ItemPosition(5000, 3000, 3000), 3);

    final ManualClock clock = new ManualClock();
    final FlagRecorder recorder = new FlagRecorder();
    final VariableHolder holder = new VariableHolder(clock, recorder);
    final DroneModel plant;
    final PlatformParameters parameters;
    final ReachAvoidController controller;
    private final VariableHolder.ProgramPort program = holder.claimProgramPort();
    private GustWind wind = GustWind.calm();

    DroneClosedLoop(Pose start, long seed) {
        Platform platform = new ArDrone2();
        parameters = platform.defaults();
        plant = (DroneModel) platform.newPlant(parameters, start);
        RandomSource random = RandomSource.seeded(seed);
        DeferredPlanning planning = new DeferredPlanning(clock, random.split(), 5_000, 10);
        controller = new ReachAvoidController(clock, holder, platform, parameters, WORLD,
                platform.newTracker(parameters, plant.actuators()), planning, PlannerSettings.forPlatform(platform), recorder,
                2 * parameters.radiusMm() + parameters.qdMm());
        VariableHolder.PositionPort sensor = holder.claimPositionPort();
        clock.schedulePeriodic(0, PHYSICS_STEP_MICROS, () -> {
            plant.step(PHYSICS_STEP_MICROS / 1e6, wind.now(), random);
            wind.advance(PHYSICS_STEP_MICROS / 1e6);
        });
        clock.schedulePeriodic(0, parameters.sensorPeriodMicros(),
                () -> sensor.record(plant.pose().position(), plant.pose().yawRad()));
        controller.start();
        clock.advanceBy(1);
    }

    void wind(GustWind newWind) {
        wind = newWind;
    }

    void doReachAvoid(ItemPosition target, Obstacles unsafe) {
        clock.execute(() -> program.doReachAvoid(target, unsafe));
        clock.advanceBy(1);
    }

    void runFor(double seconds) {
        clock.advanceBy((long) (seconds * 1e6));
    }

    double timeS() {
        return clock.nowMicros() / 1e6;
    }

    /**
     * Runs until {@code done} or {@code failed} is set, or until {@code limitS} more seconds,
     * in steps of the program period; returns the seconds it took, or -1 if neither was set.
     */
    double runUntilDoneOrFailed(double limitS) {
        double start = timeS();
        while (timeS() - start < limitS) {
            runFor(parameters.programPeriodS());
            if (holder.flags().done() || holder.flags().failed()) {
                return timeS() - start;
            }
            if (!holder.flags().active()) {
                return -1;
            }
        }
        return -1;
    }
}
