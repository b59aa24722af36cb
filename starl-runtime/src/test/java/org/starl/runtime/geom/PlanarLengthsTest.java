package org.starl.runtime.geom;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import org.junit.jupiter.api.Test;

/**
 * {@link PlanarLengths} answers as {@code Math.hypot} does, to the bit: on bounds far from the
 * length, on bounds a few ulps from it either way (where the sum of squares alone would be
 * wrong), and on the values outside its fast path (zero, tiny, huge, infinite, NaN, bounds that
 * are not positive).
 */
class PlanarLengthsTest {

    @Property(tries = 3000)
    void answersAsHypotDoesNearAndFarFromTheBound(@ForAll("coordinates") double dx, @ForAll("coordinates") double dy,
                                                   @ForAll("offsets") int ulps, @ForAll("scales") double scale) {
        double hypot = Math.hypot(dx, dy);
        // Bounds at the length itself, a few ulps either side, at the sum of squares' root, and far off.
        double[] bounds = {hypot, step(hypot, ulps), Math.sqrt(dx * dx + dy * dy), step(Math.sqrt(dx * dx + dy * dy), ulps),
            hypot * scale};
        for (double bound : bounds) {
            assertThat(PlanarLengths.atMost(dx, dy, bound)).as("atMost(%s, %s, %s)", dx, dy, bound)
                    .isEqualTo(hypot <= bound);
            assertThat(PlanarLengths.below(dx, dy, bound)).as("below(%s, %s, %s)", dx, dy, bound)
                    .isEqualTo(hypot < bound);
            double factor = 1.5;
            assertThat(bits(PlanarLengths.scaledUpTo(dx, dy, factor, bound)))
                    .as("scaledUpTo(%s, %s, %s, %s)", dx, dy, factor, bound).isEqualTo(bits(Math.min(bound, factor * hypot)));
        }
    }

    @Test
    void valuesOutsideTheFastPathGoThroughHypot() {
        List<Double> values = List.of(0.0, -0.0, Double.MIN_VALUE, 1e-160, -1e-120, 1e160, -1e200, Double.MAX_VALUE,
                Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.NaN, 3.0, -4.0);
        for (double dx : values) {
            for (double dy : values) {
                double hypot = Math.hypot(dx, dy);
                for (double bound : values) {
                    assertThat(PlanarLengths.atMost(dx, dy, bound)).isEqualTo(hypot <= bound);
                    assertThat(PlanarLengths.below(dx, dy, bound)).isEqualTo(hypot < bound);
                    for (double factor : List.of(0.0, 1.5, Double.POSITIVE_INFINITY, Double.NaN)) {
                        assertThat(bits(PlanarLengths.scaledUpTo(dx, dy, factor, bound)))
                                .as("scaledUpTo(%s, %s, %s, %s)", dx, dy, factor, bound)
                                .isEqualTo(bits(Math.min(bound, factor * hypot)));
                    }
                }
            }
        }
    }

    @Test
    void aTrackersQuestionsAreAnsweredAsBefore() {
        // A Create 50 mm from its way-point, asked whether it is within 50 mm: exactly at the bound.
        assertThat(PlanarLengths.atMost(30, 40, 50)).isTrue();
        assertThat(PlanarLengths.below(30, 40, 50)).isFalse();
        assertThat(PlanarLengths.atMost(30, 40.000001, 50)).isFalse();
        assertThat(PlanarLengths.scaledUpTo(3000, 4000, 1.0, 300)).isEqualTo(300);
        assertThat(PlanarLengths.scaledUpTo(30, 40, 1.0, 300)).isEqualTo(50);
    }

    /** The value's bits: a trace tells -0.0 from 0.0, and NaN must equal NaN here. */
    private static long bits(double value) {
        return Double.doubleToLongBits(value);
    }

    private static double step(double value, int ulps) {
        double result = value;
        for (int i = 0; i < Math.abs(ulps); i++) {
            result = ulps > 0 ? Math.nextUp(result) : Math.nextDown(result);
        }
        return result;
    }

    @Provide
    Arbitrary<Double> coordinates() {
        return Arbitraries.oneOf(Arbitraries.doubles().between(-1e9, 1e9), Arbitraries.doubles().between(-10, 10),
                Arbitraries.integers().between(-100_000, 100_000).map(Integer::doubleValue));
    }

    @Provide
    Arbitrary<Integer> offsets() {
        return Arbitraries.integers().between(-6, 6);
    }

    @Provide
    Arbitrary<Double> scales() {
        return Arbitraries.of(0.5, 0.999999, 1.000001, 2.0, 1e6);
    }
}
