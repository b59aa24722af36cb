package org.starl.platforms.ardrone2;

import org.starl.platforms.ardrone2.control.DroneLimits;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.platform.PlatformParameters;
import org.starl.runtime.random.RandomSource;

/**
 * Model and tracker in closed loop without the controller, at the simulator's rates: physics
 * every 10 ms, a fix and a tracker step every control period (the fix first), wind from a
 * {@link GustWind}.
 */
final class Flight {
    static final double PHYSICS_STEP_S = 0.01;

    final PlatformParameters parameters;
    final DroneModel model;
    final DroneTracker tracker;
    final GustWind wind;
    private final RandomSource noise;
    private final int stepsPerControl;
    private long physicsSteps;
    private ItemPosition waypoint;
    private double fixNoiseMm;

    Flight(Pose start, GustWind wind, long seed) {
        this(ArDrone2.PARAMETERS, new DroneModel(Airframe.AR_DRONE_2_INDOOR_HULL, DroneLimits.INDOOR, start),
                wind, seed);
    }

    Flight(PlatformParameters parameters, DroneModel model, GustWind wind, long seed) {
        this(parameters, model, TrackerGains.DEFAULT, wind, seed);
    }

    Flight(PlatformParameters parameters, DroneModel model, TrackerGains gains, GustWind wind, long seed) {
        this.parameters = parameters;
        this.model = model;
        this.tracker = new DroneTracker(gains, model);
        this.wind = wind;
        this.noise = RandomSource.seeded(seed);
        this.stepsPerControl = (int) Math.round(parameters.controlPeriodS() / PHYSICS_STEP_S);
    }

    /** Adds Gaussian noise of {@code sigmaMm} per axis to the fixes the tracker sees. */
    Flight withFixNoise(double sigmaMm) {
        fixNoiseMm = sigmaMm;
        return this;
    }

    void goTo(ItemPosition target) {
        waypoint = target;
    }

    double timeS() {
        return physicsSteps * PHYSICS_STEP_S;
    }

    ItemPosition position() {
        return model.pose().position();
    }

    /** One physics step, preceded by a fix and a tracker step when one is due. */
    void tick() {
        if (waypoint != null && physicsSteps % stepsPerControl == 0) {
            tracker.step(fix(), waypoint, parameters.controlPeriodS());
        }
        model.step(PHYSICS_STEP_S, wind.now(), noise);
        wind.advance(PHYSICS_STEP_S);
        physicsSteps++;
    }

    private Pose fix() {
        Pose pose = model.pose();
        if (fixNoiseMm == 0) {
            return pose;
        }
        ItemPosition p = pose.position();
        return Pose.of(p.x() + fixNoiseMm * noise.nextGaussian(), p.y() + fixNoiseMm * noise.nextGaussian(),
                p.z() + fixNoiseMm * noise.nextGaussian(), pose.yawRad());
    }

    void runFor(double seconds) {
        long end = physicsSteps + Math.round(seconds / PHYSICS_STEP_S);
        while (physicsSteps < end) {
            tick();
        }
    }
}
