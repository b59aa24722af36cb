package org.starl.runtime.geom;

/**
 * How far a point is from a straight segment: the distance to the segment's closest point.
 *
 * <p>Written out, not through JOML's {@code Intersectiond.findClosestPointOnLineSegment}:
 * {@code starl bench geometry} finds JOML's distance in space differs in the last bits for
 * about one segment in nine, and is NaN for a segment of no length (the planar one is the same
 * bits, but takes 2.4 times as long through a vector); a simulated trace must not change by an
 * ulp, and {@code starl android} ships the runtime's classes to the phone without JOML.
 */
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
        double lengthSquared = ex * ex + ey * ey + ez * ez;
        double t = 0;
        if (lengthSquared > 0) {
            t = ((p.x() - a.x()) * ex + (p.y() - a.y()) * ey + (p.z() - a.z()) * ez) / lengthSquared;
            t = Math.max(0, Math.min(1, t));
        }
        double dx = p.x() - (a.x() + t * ex);
        double dy = p.y() - (a.y() + t * ey);
        double dz = p.z() - (a.z() + t * ez);
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }

    /**
     * The distance from ({@code x}, {@code y}) to the segment ({@code ax}, {@code ay})-({@code bx},
     * {@code by}) in the plane, mm. A segment of no length is its end point.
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
}
