package org.starl.runtime.geom;

import org.joml.Intersectiond;
import org.joml.Vector3d;

/** How far a point is from a straight segment: the distance to the segment's closest point. */
public final class Segments {
    private Segments() {
    }

    /**
     * The distance from {@code p} to the segment {@code a}-{@code b}, mm; in the plane
     * ({@code z} ignored) when {@code dims} is 2. A segment of no length is its end point.
     */
    public static double distanceMm(ItemPosition p, ItemPosition a, ItemPosition b, int dims) {
        if (dims == 2) {
            return planarDistanceMm(p.x(), p.y(), a.x(), a.y(), b.x(), b.y());
        }
        double ex = b.x() - a.x();
        double ey = b.y() - a.y();
        double ez = b.z() - a.z();
        if (!(ex * ex + ey * ey + ez * ez > 0)) {
            // JOML divides by the length without looking; here a point segment is its start (and NaN stays NaN).
            double t = 0;
            return distance(p.x() - (a.x() + t * ex), p.y() - (a.y() + t * ey), p.z() - (a.z() + t * ez));
        }
        Vector3d closest = Intersectiond.findClosestPointOnLineSegment(a.x(), a.y(), a.z(), b.x(), b.y(), b.z(),
                p.x(), p.y(), p.z(), new Vector3d());
        // Not closest.distance(p): JOML sums the squares in another order, and the distance must not move by an ulp.
        return distance(p.x() - closest.x, p.y() - closest.y, p.z() - closest.z);
    }

    /**
     * The distance from ({@code x}, {@code y}) to the segment ({@code ax}, {@code ay})-({@code bx},
     * {@code by}) in the plane, mm. A segment of no length is its end point.
     *
     * <p>Written out rather than through JOML's 3D form at {@code z = 0} (JOML has no planar
     * one), though that gives the same bits: this runs for every edge of every prism at every
     * clearance test of the planner, and JOML's form wants a {@link Vector3d} per call. On a
     * desktop JVM the two ran at the same speed (13–19 ns a call, escape analysis removes the
     * vector), but the phone's planner runs on ART, whose compiler cannot be relied on to.
     */
    public static double planarDistanceMm(double x, double y, double ax, double ay, double bx, double by) {
        double ex = bx - ax;
        double ey = by - ay;
        double lengthSquared = ex * ex + ey * ey;
        double t = lengthSquared == 0 ? 0 : ((x - ax) * ex + (y - ay) * ey) / lengthSquared;
        t = Math.max(0, Math.min(1, t));
        double dx = x - (ax + t * ex);
        double dy = y - (ay + t * ey);
        return Math.sqrt(dx * dx + dy * dy);
    }

    private static double distance(double dx, double dy, double dz) {
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }
}
