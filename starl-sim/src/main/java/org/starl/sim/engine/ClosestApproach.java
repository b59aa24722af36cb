package org.starl.sim.engine;

import java.util.Arrays;
import org.starl.runtime.time.Clock;

/**
 * Keeps the smallest gap between any two robots' bodies over a run (and so its largest
 * overlap), with the pair and the time, at a cost per neighbour rather than per pair, and
 * mostly not even that: each robot keeps a lower bound on its gap to every other robot, which
 * a step lowers by how far the robot's move differs from the team's (see {@link #update})
 * plus how far any robot's does. Only a robot whose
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
    /** How far each robot has moved since the last update, and the bounding box of those moves. */
    private final double[] moveX;
    private final double[] moveY;
    private final double[] moveZ;
    private double minX;
    private double minY;
    private double minZ;
    private double maxX;
    private double maxY;
    private double maxZ;
    private final SpatialGrid.Walk walk;

    private double gapMm = Double.POSITIVE_INFINITY;
    private int robot = -1;
    private int other = -1;
    private long atMicros;

    ClosestApproach(double[] radiusMm, int[] dims, double largestRadiusMm, SpatialGrid grid) {
        this.radiusMm = radiusMm;
        this.dims = dims;
        this.largestRadiusMm = largestRadiusMm;
        this.grid = grid;
        this.walk = grid.walk();
        int n = radiusMm.length;
        this.clearanceMm = new double[n];
        Arrays.fill(clearanceMm, Double.NEGATIVE_INFINITY);
        this.moveX = new double[n];
        this.moveY = new double[n];
        this.moveZ = new double[n];
    }

    /** Robot {@code i} moved by (dx, dy, dz) since the last {@link #update}. */
    void moved(int i, double dx, double dy, double dz) {
        moveX[i] = dx;
        moveY[i] = dy;
        moveZ[i] = dz;
        minX = Math.min(minX, dx);
        minY = Math.min(minY, dy);
        minZ = Math.min(minZ, dz);
        maxX = Math.max(maxX, dx);
        maxY = Math.max(maxY, dy);
        maxZ = Math.max(maxZ, dz);
    }

    /**
     * The robots are now at {@code x, y, z}, moved as told since the last update; the grid
     * holds every robot within {@code offGridMm} of its position (in the plane).
     */
    void update(double[] x, double[] y, double[] z, double offGridMm, long nowMicros) {
        int n = clearanceMm.length;
        // A pair's gap shrinks by at most |d_i - d_j| <= |d_i - c| + |d_j - c|, for the robots'
        // moves d and any one vector c: the middle of the moves' bounding box, so that robots
        // moving alike (a team in formation) barely wear their bounds down.
        double cx = (minX + maxX) / 2;
        double cy = (minY + maxY) / 2;
        double cz = (minZ + maxZ) / 2;
        double spreadMm = Math.sqrt((maxX - minX) * (maxX - minX) + (maxY - minY) * (maxY - minY)
                + (maxZ - minZ) * (maxZ - minZ)) / 2;
        for (int i = 0; i < n; i++) {
            double ox = moveX[i] - cx;
            double oy = moveY[i] - cy;
            double oz = moveZ[i] - cz;
            clearanceMm[i] -= Math.sqrt(ox * ox + oy * oy + oz * oz) + spreadMm;
            if (clearanceMm[i] < gapMm) {
                measure(i, x, y, z, offGridMm, nowMicros);
            }
        }
        minX = Double.POSITIVE_INFINITY;
        minY = Double.POSITIVE_INFINITY;
        minZ = Double.POSITIVE_INFINITY;
        maxX = Double.NEGATIVE_INFINITY;
        maxY = Double.NEGATIVE_INFINITY;
        maxZ = Double.NEGATIVE_INFINITY;
    }

    private void measure(int i, double[] x, double[] y, double[] z, double offGridMm, long nowMicros) {
        double horizonMm = gapMm + HORIZON_MM;
        double nearestMm = Double.POSITIVE_INFINITY;
        for (int j = walk.from(x[i], y[i], horizonMm + radiusMm[i] + largestRadiusMm + offGridMm); j >= 0;
                j = walk.next()) {
            if (j == i) {
                continue;
            }
            double dx = x[i] - x[j];
            double dy = y[i] - y[j];
            double dz = dims[i] == 3 || dims[j] == 3 ? z[i] - z[j] : 0;
            double reach = radiusMm[i] + radiusMm[j];
            double bound = Math.min(horizonMm, nearestMm) + reach;
            double squared = dx * dx + dy * dy + dz * dz;
            // Square roots only for a pair nearer than any so far.
            if (bound > 0 && squared < bound * bound) {
                double gap = Math.sqrt(squared) - reach;
                nearestMm = Math.min(nearestMm, gap);
                if (gap < gapMm) {
                    gapMm = gap;
                    robot = Math.min(i, j);
                    other = Math.max(i, j);
                    atMicros = nowMicros;
                }
            }
        }
        // Any robot the grid did not give is more than the horizon away.
        clearanceMm[i] = Math.min(nearestMm, horizonMm);
    }

    /** The closest two robots came, or null if the run has fewer than two. */
    ClosestRobots closest() {
        return robot < 0 ? null : new ClosestRobots(robot, other, gapMm, Clock.seconds(atMicros));
    }
}
