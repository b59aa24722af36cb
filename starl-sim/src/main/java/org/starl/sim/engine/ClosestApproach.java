package org.starl.sim.engine;

import java.util.function.IntConsumer;
import org.starl.runtime.time.Clock;

/**
 * Keeps the smallest gap between any two robots' bodies over a run (and so its largest
 * overlap), with the pair and the time. Only pairs that could beat the record are looked at:
 * the grid is asked for the robots within the record plus both radii, so the cost is per
 * neighbour, not per pair.
 */
final class ClosestApproach {
    private final double[] radiusMm;
    private final int[] dims;
    private final double largestRadiusMm;
    private final SpatialGrid grid;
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
    }

    /**
     * Measures robot {@code i}'s gap to every other robot, at positions {@code x, y, z}; the
     * grid holds every robot within {@code offGridMm} of its position (in the plane).
     */
    void measure(int i, double[] x, double[] y, double[] z, double offGridMm, long nowMicros) {
        visitor.robot = i;
        visitor.x = x;
        visitor.y = y;
        visitor.z = z;
        visitor.nowMicros = nowMicros;
        grid.forEachNear(x[i], y[i], gapMm + radiusMm[i] + largestRadiusMm + offGridMm, visitor);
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

        @Override
        public void accept(int j) {
            if (j == robot) {
                return;
            }
            double dx = x[robot] - x[j];
            double dy = y[robot] - y[j];
            double dz = dims[robot] == 3 || dims[j] == 3 ? z[robot] - z[j] : 0;
            double reach = radiusMm[robot] + radiusMm[j];
            double bound = gapMm + reach;
            double squared = dx * dx + dy * dy + dz * dz;
            // Square roots only for a pair that may set a record.
            if (bound > 0 && squared < bound * bound) {
                double gap = Math.sqrt(squared) - reach;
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
