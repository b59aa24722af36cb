package org.starl.runtime.avoid;

import java.util.Arrays;
import org.starl.runtime.geom.PlanarLengths;

/**
 * The other robots one robot sensed around it in one control step: for each, its id, where its
 * centre is, how fast it moves and how large it is. Kept as parallel arrays and refilled every
 * step, because a robot in a crowd senses dozens of others every 50 ms: an object per robot
 * sensed was a quarter of the bytes a 256-robot race allocated (1.97 GB in all, 1.44 GB
 * without them).
 */
public final class SensedRobots {
    private int size;
    private int[] ids = new int[8];
    private double[] xMm = new double[8];
    private double[] yMm = new double[8];
    private double[] zMm = new double[8];
    private double[] vxMmPerS = new double[8];
    private double[] vyMmPerS = new double[8];
    private double[] radiusMm = new double[8];

    /** Forgets every robot sensed. */
    public void clear() {
        size = 0;
    }

    /**
     * Adds one robot sensed.
     *
     * @param id       its id (-1 for a body that is not a robot of the team)
     * @param x        its centre, mm
     * @param y        its centre, mm
     * @param z        its centre, mm (0 for a ground robot)
     * @param vx       its velocity, mm/s
     * @param vy       its velocity, mm/s
     * @param radius   the radius of its body, mm
     */
    public void add(int id, double x, double y, double z, double vx, double vy, double radius) {
        if (size == ids.length) {
            grow();
        }
        ids[size] = id;
        xMm[size] = x;
        yMm[size] = y;
        zMm[size] = z;
        vxMmPerS[size] = vx;
        vyMmPerS[size] = vy;
        radiusMm[size] = radius;
        size++;
    }

    /** How many robots were sensed. */
    public int size() {
        return size;
    }

    /** True if none was. */
    public boolean isEmpty() {
        return size == 0;
    }

    /** The {@code k}-th robot's id. */
    public int id(int k) {
        return ids[k];
    }

    /** The {@code k}-th robot's centre, mm. */
    public double xMm(int k) {
        return xMm[k];
    }

    /** The {@code k}-th robot's centre, mm. */
    public double yMm(int k) {
        return yMm[k];
    }

    /** The {@code k}-th robot's centre, mm. */
    public double zMm(int k) {
        return zMm[k];
    }

    /** The {@code k}-th robot's velocity, mm/s. */
    public double vxMmPerS(int k) {
        return vxMmPerS[k];
    }

    /** The {@code k}-th robot's velocity, mm/s. */
    public double vyMmPerS(int k) {
        return vyMmPerS[k];
    }

    /** The {@code k}-th robot's speed in the plane, mm/s. */
    public double planarSpeedMmPerS(int k) {
        return PlanarLengths.length(vxMmPerS[k], vyMmPerS[k]);
    }

    /** The radius of the {@code k}-th robot's body, mm. */
    public double radiusMm(int k) {
        return radiusMm[k];
    }

    private void grow() {
        int capacity = 2 * ids.length;
        ids = Arrays.copyOf(ids, capacity);
        xMm = Arrays.copyOf(xMm, capacity);
        yMm = Arrays.copyOf(yMm, capacity);
        zMm = Arrays.copyOf(zMm, capacity);
        vxMmPerS = Arrays.copyOf(vxMmPerS, capacity);
        vyMmPerS = Arrays.copyOf(vyMmPerS, capacity);
        radiusMm = Arrays.copyOf(radiusMm, capacity);
    }
}
