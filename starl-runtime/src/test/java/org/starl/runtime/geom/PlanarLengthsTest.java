package org.starl.runtime.geom;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import org.assertj.core.data.Percentage;
import org.junit.jupiter.api.Test;

/**
 * {@link PlanarLengths#length} is the planar length to within two ulps of {@code Math.hypot}
 * at every scale a world or a velocity has, and exactly {@code Math.hypot} where the sum of
 * squares would overflow or underflow (huge, tiny, infinite, NaN components).
 */
class PlanarLengthsTest {

    @Property(tries = 3000)
    void isWithinTwoUlpsOfHypot(@ForAll("coordinates") double dx, @ForAll("coordinates") double dy) {
        double hypot = Math.hypot(dx, dy);
        assertThat(PlanarLengths.length(dx, dy)).as("length(%s, %s)", dx, dy)
                .isBetween(hypot - 2 * Math.ulp(hypot), hypot + 2 * Math.ulp(hypot));
    }

    @Test
    void componentsBeyondTheSumOfSquaresGoThroughHypot() {
        List<Double> values = List.of(0.0, -0.0, Double.MIN_VALUE, 1e-160, -1e-120, 1e160, -1e200, Double.MAX_VALUE,
                Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.NaN);
        for (double dx : values) {
            for (double dy : values) {
                assertThat(Double.doubleToLongBits(PlanarLengths.length(dx, dy))).as("length(%s, %s)", dx, dy)
                        .isEqualTo(Double.doubleToLongBits(Math.hypot(dx, dy)));
            }
        }
        // Finite and not zero: never infinite, never zero, where the plain sum of squares would be.
        assertThat(PlanarLengths.length(3e200, 4e200)).isCloseTo(5e200, Percentage.withPercentage(1e-12));
        assertThat(PlanarLengths.length(3e-200, 4e-200)).isPositive();
    }

    @Test
    void aRightTrianglesSidesGiveItsHypotenuseExactly() {
        assertThat(PlanarLengths.length(30, 40)).isEqualTo(50);
        assertThat(PlanarLengths.length(-3000, 4000)).isEqualTo(5000);
        assertThat(PlanarLengths.length(0, -7)).isEqualTo(7);
    }

    @Provide
    Arbitrary<Double> coordinates() {
        // Rooms and velocities, and every scale from 1e-90 to 1e140 the sum of squares still holds.
        Arbitrary<Double> anyScale = Arbitraries.doubles().between(-10, 10)
                .flatMap(mantissa -> Arbitraries.integers().between(-90, 140).map(e -> mantissa * Math.pow(10, e)));
        return Arbitraries.oneOf(Arbitraries.doubles().between(-1e9, 1e9), Arbitraries.doubles().between(-10, 10),
                anyScale, Arbitraries.integers().between(-100_000, 100_000).map(Integer::doubleValue));
    }
}
