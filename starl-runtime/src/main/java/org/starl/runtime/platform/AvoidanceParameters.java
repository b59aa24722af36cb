package org.starl.runtime.platform;

/**
 * How a platform's robots keep out of each other's way under {@code doReachAvoid}
 * (reciprocal collision avoidance, docs/semantics.md §3).
 *
 * @param timeHorizonS      how far ahead, s, a robot avoids collisions with other robots: a longer
 *                          horizon turns earlier and more gently, a shorter one lets robots come closer
 * @param cruiseSpeedMmPerS the speed a robot wants while it avoids others, mm/s (its tracker's cruise)
 * @param referenceAheadMm  0 for a robot that moves in any direction (a quadrotor); for a
 *                          unicycle (a Create) how far ahead of its axle lies the point whose
 *                          velocity it steers: that point's velocity is fully controllable, and a
 *                          disc of radius + this round it holds the whole robot
 * @param clearanceMm       kept between bodies beyond their radii, mm: at least how far the robot's
 *                          velocity tracking lags behind what avoidance asks (an aircraft's inertia)
 * @param stuckAfterS       how long a robot may make no progress towards its way-point before it
 *                          gives the call up as blocked, s
 */
public record AvoidanceParameters(double timeHorizonS, double cruiseSpeedMmPerS, double referenceAheadMm,
                                  double clearanceMm, double stuckAfterS) {

    /** Checks the ranges. */
    public AvoidanceParameters {
        if (!(timeHorizonS > 0) || Double.isInfinite(timeHorizonS)) {
            throw new IllegalArgumentException("timeHorizonS must be a positive number, was " + timeHorizonS);
        }
        if (!(cruiseSpeedMmPerS > 0) || Double.isInfinite(cruiseSpeedMmPerS)) {
            throw new IllegalArgumentException("cruiseSpeedMmPerS must be a positive number, was " + cruiseSpeedMmPerS);
        }
        if (!(referenceAheadMm >= 0) || Double.isInfinite(referenceAheadMm)) {
            throw new IllegalArgumentException("referenceAheadMm must be a number >= 0, was " + referenceAheadMm);
        }
        if (!(clearanceMm >= 0) || Double.isInfinite(clearanceMm)) {
            throw new IllegalArgumentException("clearanceMm must be a number >= 0, was " + clearanceMm);
        }
        if (!(stuckAfterS > 0) || Double.isInfinite(stuckAfterS)) {
            throw new IllegalArgumentException("stuckAfterS must be a positive number, was " + stuckAfterS);
        }
    }

    /**
     * What a platform that chooses nothing gets: a 2 s horizon, its top speed, holonomic, 50 mm
     * of clearance, stuck after 8 s.
     */
    public static AvoidanceParameters defaultsFor(double maxSpeedMmPerS) {
        return new AvoidanceParameters(2.0, maxSpeedMmPerS, 0, 50, 8.0);
    }
}
