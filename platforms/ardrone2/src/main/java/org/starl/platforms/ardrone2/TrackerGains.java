package org.starl.platforms.ardrone2;

/**
 * The gains of {@link DroneTracker}. Horizontally a cascade: position error to a desired
 * velocity (proportional, capped at the top speed), velocity error to a desired acceleration
 * (proportional plus integral, plus the still-air drag at the desired velocity), the
 * acceleration to pitch and roll. Together this is a PD law on position with a slow integral
 * that learns the wind.
 *
 * @param positionGainPerS            desired velocity per mm of position error (in 3D: gaz is its vertical part), 1/s
 * @param maxSpeedMmPerS              cap on the desired horizontal speed, mm/s (the vertical part is capped by
 *                                    the vertical limit; the whole vector is scaled, keeping its direction)
 * @param velocityGainPerS            desired acceleration per mm/s of velocity error, 1/s
 * @param velocityIntegralGainPerS2   growth of the integral term per mm/s of velocity error, 1/s²
 * @param integralLimitMmPerS2        cap on the integral term (the largest wind force it may cancel), mm/s²
 * @param dragFeedForwardPerS         acceleration per mm/s of desired velocity to beat still-air drag, 1/s
 * @param yawGainPerS                 yaw rate per radian of heading error, 1/s (capped by the yaw limit)
 * @param faceBeyondMm                turns to face the way-point only when farther than this horizontally, mm
 * @param velocityFilterS             time constant of the low-pass filter on the velocity estimated from fixes, s
 */
public record TrackerGains(double positionGainPerS, double maxSpeedMmPerS, double velocityGainPerS,
                           double velocityIntegralGainPerS2, double integralLimitMmPerS2, double dragFeedForwardPerS,
                           double yawGainPerS, double faceBeyondMm, double velocityFilterS) {

    /** The gains chosen for the AR.Drone 2.0 indoors (docs/platforms.md). */
    public static final TrackerGains DEFAULT = new TrackerGains(
            1.5, 1000, 4.0, 3.0, 1500, 0.5, 2.0, 400, 0.05);

    /** Gains from nine comma-separated numbers in the order of the components (for tuning tools). */
    public static TrackerGains parse(String text) {
        String[] parts = text.split(",");
        if (parts.length != 9) {
            throw new IllegalArgumentException("nine gains expected, got " + parts.length + ": " + text);
        }
        double[] g = new double[9];
        for (int i = 0; i < 9; i++) {
            g[i] = Double.parseDouble(parts[i].trim());
        }
        return new TrackerGains(g[0], g[1], g[2], g[3], g[4], g[5], g[6], g[7], g[8]);
    }

    /** Checks the ranges. */
    public TrackerGains {
        if (!(positionGainPerS > 0 && maxSpeedMmPerS > 0 && velocityGainPerS > 0 && yawGainPerS >= 0)) {
            throw new IllegalArgumentException("position, speed, velocity and altitude gains must be positive");
        }
        if (!(velocityIntegralGainPerS2 >= 0 && integralLimitMmPerS2 >= 0 && dragFeedForwardPerS >= 0
                && faceBeyondMm >= 0 && velocityFilterS >= 0)) {
            throw new IllegalArgumentException("integral, feed-forward, facing distance and filter must be non-negative");
        }
    }
}
