package org.starl.runtime.geom;

/**
 * Angles in radians brought into (-π, π], the one range headings and heading errors are
 * kept in. Two ways, because they round differently and each caller keeps the one its
 * results were made with (a simulation trace must not change by an ulp):
 * {@link #wrapRad} goes through {@code atan2}, {@link #wrapByTurnsRad} adds or subtracts
 * whole turns. JOML has no such normalisation ({@code org.joml.Math} stops at sine, cosine
 * and their friends), so these are written out here.
 */
public final class Angles {
    /** Beyond this many turns {@link #wrapByTurnsRad} stops stepping. */
    static final int MAX_TURNS = 32;

    private Angles() {
    }

    /**
     * {@code angleRad} in (-π, π]: an angle already there is returned unchanged (to the bit),
     * any other as {@code atan2(sin, cos)} of it, which rounds to the range's ends: {@code -π}
     * itself, for one, comes back as {@code -π}. For headings and heading errors.
     */
    public static double wrapRad(double angleRad) {
        if (angleRad > -Math.PI && angleRad <= Math.PI) {
            return angleRad;
        }
        return Math.atan2(Math.sin(angleRad), Math.cos(angleRad));
    }

    /**
     * {@code angleRad} in (-π, π] by adding or subtracting {@code 2π} until it is there: for
     * angles a turn or two out, such as the difference of two {@code atan2} results. An angle
     * more than {@value #MAX_TURNS} turns out (where the steps would take long, or forever
     * once {@code 2π} is below the angle's ulp) and an infinite one go to {@link #wrapRad}.
     */
    public static double wrapByTurnsRad(double angleRad) {
        if (!(Math.abs(angleRad) <= MAX_TURNS * 2 * Math.PI)) {
            return Double.isNaN(angleRad) ? angleRad : wrapRad(angleRad);
        }
        double angle = angleRad;
        while (angle < 0) {
            angle += 2 * Math.PI;
        }
        while (angle > Math.PI) {
            angle -= 2 * Math.PI;
        }
        return angle;
    }
}
