package org.starl.runtime.geom;

/**
 * How a planar length {@code Math.hypot(dx, dy)} compares with a bound, with the answer
 * {@code Math.hypot} gives and, almost always, without computing it. On JDK 17
 * {@code Math.hypot} is FDLIBM's algorithm in Java with no intrinsic, some 40 ns a call, and at
 * 256 robots the trackers' and the avoidance's calls of it were 12% of a race's samples;
 * {@code Math.sqrt(dx * dx + dy * dy)} is a few nanoseconds. The two differ by a few ulps at
 * most (hypot is within one ulp of the true length, the square root of the rounded sum of
 * squares within two), so where the sum of squares puts the length farther than
 * {@link #MARGIN} (relative) from the bound it answers the question, and only within that hair
 * of the bound is {@code Math.hypot} computed. Every answer is the one {@code Math.hypot}
 * would give, so no simulated trace changes by a bit; values too large or too small for the
 * sum of squares (beyond about 10<sup>150</sup> or below 10<sup>-100</sup>) and bounds that are
 * not positive and finite always go through {@code Math.hypot}.
 */
public final class PlanarLengths {
    /** The relative distance from a bound within which {@code Math.hypot} decides: far above the few ulps the two differ by. */
    static final double MARGIN = 1e-9;
    private static final double SMALLEST_SQUARED = 1e-200;
    private static final double LARGEST_SQUARED = 1e300;
    /** {@link #sideOf}'s answer where only {@code Math.hypot} can tell. */
    private static final int UNDECIDED = 0;

    private PlanarLengths() {
    }

    /** {@code Math.hypot(dx, dy) <= limit}. */
    public static boolean atMost(double dx, double dy, double limit) {
        int side = sideOf(dx, dy, limit);
        return side != UNDECIDED ? side < 0 : Math.hypot(dx, dy) <= limit;
    }

    /** {@code Math.hypot(dx, dy) < limit}. */
    public static boolean below(double dx, double dy, double limit) {
        int side = sideOf(dx, dy, limit);
        return side != UNDECIDED ? side < 0 : Math.hypot(dx, dy) < limit;
    }

    /**
     * {@code Math.min(cap, factor * Math.hypot(dx, dy))} for a positive, finite {@code factor}
     * and {@code cap}: a speed proportional to a distance, up to a cruise speed, say.
     */
    public static double scaledUpTo(double dx, double dy, double factor, double cap) {
        double squared = dx * dx + dy * dy;
        if (factor > 0 && factor < Double.POSITIVE_INFINITY && decidable(squared, cap)
                && factor * Math.sqrt(squared) > cap * (1 + MARGIN)) {
            // factor · hypot, and its rounding, exceed cap too: the minimum is cap.
            return cap;
        }
        return Math.min(cap, factor * Math.hypot(dx, dy));
    }

    /**
     * -1 if the length is surely below {@code limit}, 1 if surely above, {@link #UNDECIDED} if it
     * is within the margin of it or the sum of squares cannot tell.
     */
    private static int sideOf(double dx, double dy, double limit) {
        double squared = dx * dx + dy * dy;
        if (!decidable(squared, limit)) {
            return UNDECIDED;
        }
        double length = Math.sqrt(squared);
        return length > limit * (1 + MARGIN) ? 1 : length < limit * (1 - MARGIN) ? -1 : UNDECIDED;
    }

    /** True if the sum of squares is accurate enough here and the bound one a relative margin applies to. */
    private static boolean decidable(double squared, double bound) {
        return squared > SMALLEST_SQUARED && squared < LARGEST_SQUARED && bound > 0 && bound < Double.POSITIVE_INFINITY;
    }
}
