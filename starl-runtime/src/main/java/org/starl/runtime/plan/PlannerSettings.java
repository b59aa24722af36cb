package org.starl.runtime.plan;

import org.starl.runtime.platform.Platform;

/**
 * Tuning of the RRT planner.
 *
 * @param goalBias        probability that a sample is the target itself
 * @param maxNodes        the tree's size threshold: past it the planner gives up
 * @param maxSamples      samples drawn at most (each may be halved several times)
 * @param maxEdgeMm       an edge goes at most this far towards its sample
 * @param minStepMm       halving stops when the gap to the tree node falls under this
 * @param marginMm        clearance kept beyond the robot's radius, from obstacles and from the world's sides
 * @param rolloutSlack    a simulated edge may take this many times the straight-line time at top speed
 * @param rolloutExtraS   plus this many seconds (turning on the spot, taking off)
 */
public record PlannerSettings(double goalBias, int maxNodes, int maxSamples, double maxEdgeMm, double minStepMm,
                              double marginMm,
                              double rolloutSlack, double rolloutExtraS) {

    /** The settings used unless a platform or scenario says otherwise. */
    public static final PlannerSettings DEFAULT = new PlannerSettings(0.1, 1500, 6000, 800, 50,
            Platform.DEFAULT_PATH_MARGIN_MM, 3.0, 4.0);

    /** The default settings with {@code platform}'s own path margin. */
    public static PlannerSettings forPlatform(Platform platform) {
        return new PlannerSettings(DEFAULT.goalBias, DEFAULT.maxNodes, DEFAULT.maxSamples, DEFAULT.maxEdgeMm,
                DEFAULT.minStepMm, platform.pathMarginMm(), DEFAULT.rolloutSlack, DEFAULT.rolloutExtraS);
    }

    /** Checks the ranges. */
    public PlannerSettings {
        if (goalBias < 0 || goalBias > 1) {
            throw new IllegalArgumentException("goalBias must be in [0, 1], was " + goalBias);
        }
        if (maxNodes < 2 || maxSamples < 1) {
            throw new IllegalArgumentException("maxNodes must be at least 2 and maxSamples at least 1");
        }
        if (!(minStepMm > 0) || !(maxEdgeMm >= minStepMm) || marginMm < 0 || !(rolloutSlack >= 1) || rolloutExtraS < 0) {
            throw new IllegalArgumentException("minStepMm must be positive, maxEdgeMm at least minStepMm, marginMm and "
                    + "rolloutExtraS non-negative, rolloutSlack at least 1");
        }
    }
}
