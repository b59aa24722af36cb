package org.starl.sim.engine;

import java.util.Arrays;
import java.util.function.IntConsumer;
import org.starl.runtime.time.Clock;

/**
 * Keeps the smallest gap between any two robots' bodies over a run (and so its largest
 * overlap), with the pair and the time, at a cost per neighbour rather than per pair, and
 * mostly not even that: each robot keeps a lower bound on its gap to every other robot, which
 * a step lowers by how far the robot moved plus how far any robot moved. Only a robot whose
 * bound has fallen below the record could set a new one; it is measured against its
 * neighbours (the grid's robots within the record plus {@link #HORIZON_MM}), which gives it a
 * new bound.
 */
final class ClosestApproach {
    /** How far beyond the record a measured robot looks: the larger, the rarer and dearer a measurement. */
    static final double HORIZON_MM = 200;

    private final double[] radiusMm;
    private final int[] dims;
    private final double largestRadiusMm;
    private final SpatialGrid grid;
    private final double[] clearanceMm;
    private final Visitor visitor = new Visitor();

    private double gapMm = Double.POSITIVE_INFINITY;
    private int robot = -1;
    private int other = -1;
    private long atMicros;

    ClosestApproach(double[] radiusMm, int[] dims, double largestRadiusMm, SpatialGrid grid) {
        this.radiusMm = radiusMm;
        this.dims = dims;
        this.largestRadiusMm = largestRadiusMm;
        this.grid = grid;
        this.clearanceMm = new double[radiusMm.length];
        Arrays.fill(clearanceMm, Double.NEGATIVE_INFINITY);
    }

    /**
     * The robots are now at {@code x, y, z}, each {@code movedMm} (in space) from where they
     * were at the last call; the grid holds every robot within {@code offGridMm} of its
     * position (in the plane).
     */
    void update(double[] x, double[] y, double[] z, double[] movedMm, double offGridMm, long nowMicros) {
        double largestMoveMm = 0;
        for (double moved : movedMm) {
            largestMoveMm = Math.max(largestMoveMm, moved);
        }
        // A pair's gap shrinks by at most the sum of the two robots' moves.
        for (int i = 0; i < clearanceMm.length; i++) {
            clearanceMm[i] -= movedMm[i] + largestMoveMm;
        }
        for (int i = 0; i < clearanceMm.length; i++) {
            if (clearanceMm[i] < gapMm) {
                measure(i, x, y, z, offGridMm, nowMicros);
            }
        }
    }

    private void measure(int i, double[] x, double[] y, double[] z, double offGridMm, long nowMicros) {
        visitor.robot = i;
        visitor.x = x;
        visitor.y = y;
        visitor.z = z;
        visitor.nowMicros = nowMicros;
        visitor.horizonMm = gapMm + HORIZON_MM;
        visitor.nearestMm = Double.POSITIVE_INFINITY;
        grid.forEachNear(x[i], y[i], visitor.horizonMm + radiusMm[i] + largestRadiusMm + offGridMm, visitor);
        // Any robot the grid did not give is more than the horizon away.
        clearanceMm[i] = Math.min(visitor.nearestMm, visitor.horizonMm);
    }

    /** The closest two robots came, or null if the run has fewer than two. */
    ClosestRobots closest() {
        return robot < 0 ? null : new ClosestRobots(robot, other, gapMm, Clock.seconds(atMicros));
    }

    private final class Visitor implements IntConsumer {
        int robot;
        double[] x;
        double[] y;
        double[] z;
        long nowMicros;
        double horizonMm;
        double nearestMm;

        @Override
        public void accept(int j) {
            if (j == robot) {
                return;
            }
            double dx = x[robot] - x[j];
            double dy = y[robot] - y[j];
            double dz = dims[robot] == 3 || dims[j] == 3 ? z[robot] - z[j] : 0;
            double reach = radiusMm[robot] + radiusMm[j];
            double bound = Math.min(horizonMm, nearestMm) + reach;
            double squared = dx * dx + dy * dy + dz * dz;
            // Square roots only for a pair nearer than any so far.
            if (bound > 0 && squared < bound * bound) {
                double gap = Math.sqrt(squared) - reach;
                nearestMm = Math.min(nearestMm, gap);
                if (gap < gapMm) {
                    gapMm = gap;
                    ClosestApproach.this.robot = Math.min(robot, j);
                    other = Math.max(robot, j);
                    atMicros = nowMicros;
                }
            }
        }
    }
}
