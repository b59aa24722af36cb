package org.starl.runtime.geom;

/**
 * The length of a vector in the plane, the one way the controllers, the trackers and the
 * avoidance measure it. On JDK 17 {@code Math.hypot} is FDLIBM's algorithm in Java with no
 * intrinsic, some 40 ns a call; the square root of the sum of squares is a few nanoseconds, and
 * within two ulps of it. In a 256-robot race on one thread, after the trackers' comparisons had
 * already been taken off {@code Math.hypot}, its remaining calls (the avoidance's geometry, a
 * tracker's speed near its way-point) were still the top frame of 7% of the samples. Where the
 * sum of squares would overflow or lose its precision (components beyond about 10<sup>150</sup>
 * or below 10<sup>-100</sup>: a glitched fix, not a room) the length is {@code Math.hypot}'s, so
 * it is never infinite for finite components, nor zero for a vector that is not.
 */
public final class PlanarLengths {
    private static final double SMALLEST_SQUARED = 1e-200;
    private static final double LARGEST_SQUARED = 1e300;

    private PlanarLengths() {
    }

    /** √(dx² + dy²), within two ulps of {@code Math.hypot(dx, dy)}; NaN if either is NaN and neither infinite. */
    public static double length(double dx, double dy) {
        double squared = dx * dx + dy * dy;
        return squared > SMALLEST_SQUARED && squared < LARGEST_SQUARED ? Math.sqrt(squared) : Math.hypot(dx, dy);
    }
}
