package org.starl.sim.engine;

/**
 * What one robot did in a run.
 *
 * @param calls      {@code doReachAvoid} calls
 * @param done       times {@code done} was set
 * @param failed     times {@code failed} was set
 * @param gaveUp     times the planner gave up
 * @param travelledMm distance moved in the plane
 * @param crashed    true if a scripted crash stopped it
 * @param stopReason why its program stopped with an error, or null
 */
public record RobotSummary(int id, String platform, long calls, long done, long failed, long gaveUp, double travelledMm,
                           boolean crashed, String stopReason) {
}
