package org.starl.sim.engine;

/**
 * The two robots that came closest in a run: the smallest gap between their bodies (centre
 * distance minus both radii, in the plane for two ground robots and in space otherwise),
 * negative if they overlapped, and when it first happened.
 *
 * @param robot the lower id of the two
 * @param other the higher id
 * @param gapMm centre distance minus radii, mm; negative is an overlap
 * @param atS   virtual time, s (0: as placed at the start)
 */
public record ClosestRobots(int robot, int other, double gapMm, double atS) {
    /** How deeply the two overlapped, mm: 0 if they never did. */
    public double overlapMm() {
        return Math.max(0, -gapMm);
    }
}
