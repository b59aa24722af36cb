package org.starl.platforms.irobotcreate.control;

import org.starl.runtime.platform.Actuators;

/**
 * The Create's motion commands (paper Table 1), one at a time: each replaces the one before.
 * Both the plant model ({@link org.starl.platforms.irobotcreate.CreateModel}) and the Open Interface driver
 * ({@link org.starl.platforms.irobotcreate.driver.CreateMotionDriver}) implement them, mapping
 * them onto wheel speeds the same way ({@link CreateKinematics}), so the tracker drives either
 * unchanged. Out-of-range arguments are clamped to the Create's limits.
 */
public interface CreateActuators extends Actuators {

    /** Drives straight at {@code speedMmPerS} (negative = backwards), clamped to ±500 mm/s. */
    void straight(double speedMmPerS);

    /**
     * Turns in place at {@code rateRadPerS}, counter-clockwise positive; clamped so that the
     * wheels stay within ±500 mm/s ({@link CreateKinematics#maxTurnRateRadPerS()}).
     */
    void turn(double rateRadPerS);

    /**
     * Drives along an arc: the centre at {@code speedMmPerS}, turning about a point
     * {@code radiusMm} to the left (positive) or right (negative). The radius is clamped to
     * 2..2000 mm in magnitude and the speed lowered, keeping the radius, until the outer wheel
     * is within 500 mm/s.
     */
    void curve(double speedMmPerS, double radiusMm);

    /** Stops both wheels. */
    @Override
    void stop();
}
