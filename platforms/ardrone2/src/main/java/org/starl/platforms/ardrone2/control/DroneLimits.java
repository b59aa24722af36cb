package org.starl.platforms.ardrone2.control;

/**
 * The firmware's flight limits: what a full-scale PCMD argument (±1) means.
 *
 * @param maxTiltRad              largest pitch or roll the firmware will fly ({@code control:euler_angle_max})
 * @param maxVerticalSpeedMmPerS  largest climb or descent rate ({@code control:control_vz_max})
 * @param maxYawRateRadPerS       largest yaw rate ({@code control:control_yaw})
 */
public record DroneLimits(double maxTiltRad, double maxVerticalSpeedMmPerS, double maxYawRateRadPerS) {

    /** The firmware's indoor defaults: 12°, 700 mm/s, 100°/s. */
    public static final DroneLimits INDOOR = new DroneLimits(Math.toRadians(12), 700, Math.toRadians(100));

    /** The firmware's outdoor defaults: 20°, 1000 mm/s, 200°/s. */
    public static final DroneLimits OUTDOOR = new DroneLimits(Math.toRadians(20), 1000, Math.toRadians(200));

    /** Checks the ranges the firmware accepts. */
    public DroneLimits {
        if (!(maxTiltRad > 0 && maxTiltRad <= 0.52)) {
            throw new IllegalArgumentException("maxTiltRad must be in (0, 0.52], was " + maxTiltRad);
        }
        if (!(maxVerticalSpeedMmPerS >= 200 && maxVerticalSpeedMmPerS <= 2000)) {
            throw new IllegalArgumentException("maxVerticalSpeedMmPerS must be in [200, 2000], was "
                    + maxVerticalSpeedMmPerS);
        }
        if (!(maxYawRateRadPerS > 0 && maxYawRateRadPerS <= Math.toRadians(350))) {
            throw new IllegalArgumentException("maxYawRateRadPerS must be in (0, 350°/s], was " + maxYawRateRadPerS);
        }
    }

    /** {@code value} clamped to ±{@code limit}; NaN becomes 0. */
    public static double clamp(double value, double limit) {
        if (Double.isNaN(value)) {
            return 0;
        }
        return Math.max(-limit, Math.min(limit, value));
    }
}
