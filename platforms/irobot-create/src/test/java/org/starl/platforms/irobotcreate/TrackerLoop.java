package org.starl.platforms.irobotcreate;

import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.platform.Disturbance;
import org.starl.runtime.platform.PlatformParameters;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.ManualClock;

/**
 * A Create model and its tracker in closed loop on a manual clock, as a robot runs them:
 * physics every 10 ms, a position fix every sensor period, a tracker step every control
 * period on the last fix. Records when the fix first came within q_d of the way-point, the
 * longest stretch it then stayed inside, and whether it ever left.
 */
final class TrackerLoop {
    static final long PHYSICS_STEP_MICROS = 10_000;

    final ManualClock clock = new ManualClock();
    final CreateModel plant;
    final CreateTracker tracker;
    final PlatformParameters parameters;
    final ItemPosition waypoint;
    private Pose fix;
    long firstInsideMicros = -1;
    long insideSinceMicros = -1;
    long longestInsideMicros;
    boolean leftAfterEntering;
    double worstDistanceAfterEnteringMm;
    double maxWheelSpeedMmPerS;
    long lastMovingMicros;
    double worstFixDistanceMm;

    TrackerLoop(CreateModel plant, CreateTracker.Gains gains, PlatformParameters parameters, ItemPosition waypoint,
                RandomSource noise, long sensorPhaseMicros) {
        this(plant, gains, parameters, waypoint, noise, sensorPhaseMicros, 0);
    }

    /** As above, with Gaussian noise of {@code fixNoiseMm} on each coordinate of every position fix. */
    TrackerLoop(CreateModel plant, CreateTracker.Gains gains, PlatformParameters parameters, ItemPosition waypoint,
                RandomSource noise, long sensorPhaseMicros, double fixNoiseMm) {
        this.plant = plant;
        this.parameters = parameters;
        this.waypoint = waypoint;
        this.tracker = new CreateTracker(gains, plant.kinematics(), plant, IRobotCreate.AVOIDANCE.referenceAheadMm());
        this.fix = plant.pose();
        clock.schedulePeriodic(0, PHYSICS_STEP_MICROS, () -> {
            plant.step(PHYSICS_STEP_MICROS / 1e6, Disturbance.NONE, noise);
            maxWheelSpeedMmPerS = Math.max(maxWheelSpeedMmPerS, plant.speedMmPerS());
            if (plant.speedMmPerS() > 0) {
                lastMovingMicros = clock.nowMicros();
            }
        });
        clock.schedulePeriodic(sensorPhaseMicros, parameters.sensorPeriodMicros(), () -> record(noise, fixNoiseMm));
        clock.schedulePeriodic(parameters.controlPeriodMicros(), parameters.controlPeriodMicros(),
                () -> tracker.step(fix, waypoint, parameters.controlPeriodS()));
    }

    private void record(RandomSource noise, double fixNoiseMm) {
        Pose truth = plant.pose();
        fix = fixNoiseMm == 0 ? truth : Pose.of(truth.position().x() + fixNoiseMm * noise.nextGaussian(),
                truth.position().y() + fixNoiseMm * noise.nextGaussian(), 0, truth.yawRad());
        long now = clock.nowMicros();
        double distance = fix.position().planarDistance(waypoint);
        worstFixDistanceMm = Math.max(worstFixDistanceMm, distance);
        boolean inside = distance <= parameters.qdMm();
        if (firstInsideMicros >= 0) {
            worstDistanceAfterEnteringMm = Math.max(worstDistanceAfterEnteringMm, distance);
        }
        if (inside) {
            if (firstInsideMicros < 0) {
                firstInsideMicros = now;
            }
            if (insideSinceMicros < 0) {
                insideSinceMicros = now;
            }
            longestInsideMicros = Math.max(longestInsideMicros, now - insideSinceMicros);
        } else {
            if (insideSinceMicros >= 0) {
                leftAfterEntering = true;
            }
            insideSinceMicros = -1;
        }
    }

    /** Forgets what was recorded so far: the record starts again now. */
    void restartRecord() {
        firstInsideMicros = -1;
        insideSinceMicros = -1;
        longestInsideMicros = 0;
        leftAfterEntering = false;
        worstDistanceAfterEnteringMm = 0;
        worstFixDistanceMm = 0;
    }

    void runFor(double seconds) {
        clock.advanceBy((long) (seconds * 1e6));
    }

    double distanceMm() {
        return plant.pose().position().planarDistance(waypoint);
    }
}
