package org.starl.runtime.geom;

/**
 * Clearance of a robot's swept disc (in the plane) or sphere (in space) along a path: does a
 * robot of a given radius, moving along a segment, stay a given distance from every obstacle?
 *
 * <p>Exact up to {@link #RESOLUTION_MM} for any obstacle shape that reports point distances:
 * every point of a segment AB lies within |AB|/2 of A or of B, so if both ends are farther
 * than {@code required + |AB|/2} the whole segment is clear; otherwise it is halved and each
 * half checked the same way, down to the resolution.
 *
 * <p>At most {@value #MAX_HALVINGS} halvings deep: that brings any segment shorter than 2⁶⁴ mm
 * (1.8·10¹⁹ mm, far beyond any world) down to the resolution. A longer one (a glitched fix of
 * 1e300 mm), or one with an end not a number, is not judged clear: halving it would go on until
 * the thread's stack ran out.
 */
public final class Clearance {
    /** Segments shorter than this are judged by their end points. */
    public static final double RESOLUTION_MM = 1.0;
    /** How deep the halving goes before a segment is judged not clear. */
    static final int MAX_HALVINGS = 64;

    private Clearance() {
    }

    /** True if every point of segment {@code a}-{@code b} is at least {@code requiredMm} from {@code unsafe}. */
    public static boolean segmentClear(ItemPosition a, ItemPosition b, Obstacles unsafe, int dims, double requiredMm) {
        if (unsafe.isEmpty()) {
            return true;
        }
        double da = unsafe.distanceMm(a, dims);
        double db = unsafe.distanceMm(b, dims);
        return segmentClear(a, da, b, db, unsafe, dims, requiredMm);
    }

    /**
     * The same test with the ends' distances from {@code unsafe} already measured ({@code da}
     * at {@code a}, {@code db} at {@code b}), as a path checked step by step has them: each
     * step's end is the next one's start. {@code unsafe} must not be empty.
     */
    public static boolean segmentClear(ItemPosition a, double da, ItemPosition b, double db, Obstacles unsafe,
                                       int dims, double requiredMm) {
        return halvesClear(a, da, b, db, unsafe, dims, requiredMm, MAX_HALVINGS);
    }

    private static boolean halvesClear(ItemPosition a, double da, ItemPosition b, double db, Obstacles unsafe,
                                       int dims, double requiredMm, int halvingsLeft) {
        if (da < requiredMm || db < requiredMm) {
            return false;
        }
        double length = dims == 2 ? a.planarDistance(b) : a.distance(b);
        if (Math.min(da, db) - length / 2 >= requiredMm || length <= RESOLUTION_MM) {
            return true;
        }
        if (halvingsLeft == 0) {
            return false;
        }
        ItemPosition middle = new ItemPosition((a.x() + b.x()) / 2, (a.y() + b.y()) / 2, (a.z() + b.z()) / 2);
        double dm = unsafe.distanceMm(middle, dims);
        return halvesClear(a, da, middle, dm, unsafe, dims, requiredMm, halvingsLeft - 1)
                && halvesClear(middle, dm, b, db, unsafe, dims, requiredMm, halvingsLeft - 1);
    }
}
