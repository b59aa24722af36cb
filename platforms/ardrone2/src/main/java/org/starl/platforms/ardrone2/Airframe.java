package org.starl.platforms.ardrone2;

/**
 * The physical constants of the plant model. The mass is the AR.Drone 2.0's with the indoor
 * hull; the response times and the drag are modelling choices (docs/platforms.md), to be
 * identified on hardware before they are trusted to the millimetre.
 *
 * @param massKg                     M in Table 2
 * @param horizontalDragKgPerS       linear rotor and hull drag against the air, N per m/s of airspeed
 * @param verticalDragKgPerS         the same along z
 * @param attitudeTimeConstantS      first-order response of pitch and roll to their references
 * @param yawRateTimeConstantS       first-order response of the yaw rate to its reference
 * @param verticalSpeedTimeConstantS first-order response of the climb rate to gaz
 * @param hoverSpeedGainPerS         the firmware's ground-speed hold while hovering (tilt per unit of speed, as 1/s)
 * @param spinUpS                    take-off: motors spinning up, still on the ground
 * @param takeOffAltitudeMm          take-off: the height above the ground it climbs to before hovering
 * @param takeOffClimbGainPerS       take-off: climb rate per mm still to climb, capped by the vertical limit
 * @param landingSpeedMmPerS         landing: descent rate
 * @param accelerationNoiseMmPerS2   process noise: white acceleration per horizontal axis, 0 for none
 */
public record Airframe(double massKg, double horizontalDragKgPerS, double verticalDragKgPerS,
                       double attitudeTimeConstantS, double yawRateTimeConstantS, double verticalSpeedTimeConstantS,
                       double hoverSpeedGainPerS, double spinUpS, double takeOffAltitudeMm,
                       double takeOffClimbGainPerS, double landingSpeedMmPerS, double accelerationNoiseMmPerS2) {

    /** The AR.Drone 2.0 with its indoor hull, without process noise. */
    public static final Airframe AR_DRONE_2_INDOOR_HULL = new Airframe(
            0.42, 0.21, 0.30, 0.15, 0.15, 0.25, 2.0, 1.0, 1000, 2.0, 500, 0);

    /** Checks the ranges. */
    public Airframe {
        positive(massKg, "massKg");
        positive(attitudeTimeConstantS, "attitudeTimeConstantS");
        positive(yawRateTimeConstantS, "yawRateTimeConstantS");
        positive(verticalSpeedTimeConstantS, "verticalSpeedTimeConstantS");
        positive(takeOffAltitudeMm, "takeOffAltitudeMm");
        positive(takeOffClimbGainPerS, "takeOffClimbGainPerS");
        positive(landingSpeedMmPerS, "landingSpeedMmPerS");
        if (!(horizontalDragKgPerS >= 0 && verticalDragKgPerS >= 0 && hoverSpeedGainPerS >= 0 && spinUpS >= 0
                && accelerationNoiseMmPerS2 >= 0)) {
            throw new IllegalArgumentException("drag, hover gain, spin-up and noise must be non-negative");
        }
    }

    /** The same airframe with process noise of {@code sigmaMmPerS2} per horizontal axis. */
    public Airframe withAccelerationNoise(double sigmaMmPerS2) {
        return new Airframe(massKg, horizontalDragKgPerS, verticalDragKgPerS, attitudeTimeConstantS,
                yawRateTimeConstantS, verticalSpeedTimeConstantS, hoverSpeedGainPerS, spinUpS, takeOffAltitudeMm,
                takeOffClimbGainPerS, landingSpeedMmPerS, sigmaMmPerS2);
    }

    /** Horizontal drag as an acceleration per unit of airspeed, 1/s. */
    double horizontalDragPerS() {
        return horizontalDragKgPerS / massKg;
    }

    /** Vertical drag as an acceleration per unit of airspeed, 1/s. */
    double verticalDragPerS() {
        return verticalDragKgPerS / massKg;
    }

    private static void positive(double value, String name) {
        if (!(value > 0) || Double.isInfinite(value)) {
            throw new IllegalArgumentException(name + " must be positive, was " + value);
        }
    }
}
