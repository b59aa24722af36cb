package org.starl.runtime.platform;

import org.starl.runtime.time.Clock;

/**
 * The parameters of a platform that the semantics and the runtime use.
 *
 * @param qdMm                quantisation distance q_d: within it the target counts as reached
 *                            and the unsafe set as crossed
 * @param dtS                 dwell time d_t: how long reach (or crossed) must persist before
 *                            {@code done} (or {@code failed}) is set
 * @param radiusMm            the robot's radius; paths keep it (plus a margin) from obstacles
 * @param dims                2 for a ground platform (distances in the plane), 3 for an aerial one
 * @param programPeriodS      time between iterations of the program loop
 * @param controlPeriodS      time between steps of the controller and tracker
 * @param sensorPeriodS       time between position fixes
 * @param maxSpeedMmPerS      the platform's top speed, bounding the planner's simulations
 * @param waypointToleranceMm how close to an intermediate way-point counts as passing it
 * @param avoidance           how the platform's robots keep out of each other's way
 */
public record PlatformParameters(double qdMm, double dtS, double radiusMm, int dims,
                                 double programPeriodS, double controlPeriodS, double sensorPeriodS,
                                 double maxSpeedMmPerS, double waypointToleranceMm, AvoidanceParameters avoidance) {

    /** Parameters whose avoidance is {@link AvoidanceParameters#defaultsFor the default} for the top speed. */
    public PlatformParameters(double qdMm, double dtS, double radiusMm, int dims, double programPeriodS,
                              double controlPeriodS, double sensorPeriodS, double maxSpeedMmPerS,
                              double waypointToleranceMm) {
        this(qdMm, dtS, radiusMm, dims, programPeriodS, controlPeriodS, sensorPeriodS, maxSpeedMmPerS,
                waypointToleranceMm, AvoidanceParameters.defaultsFor(maxSpeedMmPerS));
    }

    /** Checks every parameter is in range. */
    public PlatformParameters {
        positive(qdMm, "qdMm");
        positive(dtS, "dtS");
        positive(radiusMm, "radiusMm");
        positive(programPeriodS, "programPeriodS");
        positive(controlPeriodS, "controlPeriodS");
        positive(sensorPeriodS, "sensorPeriodS");
        positive(maxSpeedMmPerS, "maxSpeedMmPerS");
        positive(waypointToleranceMm, "waypointToleranceMm");
        if (dims != 2 && dims != 3) {
            throw new IllegalArgumentException("dims must be 2 or 3, was " + dims);
        }
        if (avoidance == null) {
            throw new IllegalArgumentException("avoidance parameters are required");
        }
    }

    private static void positive(double value, String name) {
        if (!(value > 0) || Double.isInfinite(value)) {
            throw new IllegalArgumentException(name + " must be a positive number, was " + value);
        }
    }

    /** The same parameters with other q_d, d_t and radius (a scenario's {@code params} override). */
    public PlatformParameters withOverrides(Double newQdMm, Double newDtS, Double newRadiusMm) {
        return new PlatformParameters(newQdMm != null ? newQdMm : qdMm, newDtS != null ? newDtS : dtS,
                newRadiusMm != null ? newRadiusMm : radiusMm, dims, programPeriodS, controlPeriodS, sensorPeriodS,
                maxSpeedMmPerS, waypointToleranceMm, avoidance);
    }

    /** The program period in microseconds. */
    public long programPeriodMicros() {
        return Clock.micros(programPeriodS);
    }

    /** The control period in microseconds. */
    public long controlPeriodMicros() {
        return Clock.micros(controlPeriodS);
    }

    /** The sensor period in microseconds. */
    public long sensorPeriodMicros() {
        return Clock.micros(sensorPeriodS);
    }

    /** The dwell time in microseconds. */
    public long dtMicros() {
        return Clock.micros(dtS);
    }
}
