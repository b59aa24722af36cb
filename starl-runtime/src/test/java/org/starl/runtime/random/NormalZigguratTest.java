package org.starl.runtime.random;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.Arrays;
import org.apache.commons.math3.distribution.NormalDistribution;
import org.apache.commons.math3.stat.inference.KolmogorovSmirnovTest;
import org.junit.jupiter.api.Test;

/**
 * The ziggurat's draws are standard normal: as a whole (Kolmogorov-Smirnov against the normal
 * distribution), in the tail beyond the base layer and in the wedges, symmetric, and the same
 * bits for the same seed.
 */
class NormalZigguratTest {
    private static final int DRAWS = 1_000_000;

    private static double[] draws(long seed) {
        RandomSource random = RandomSource.seeded(seed);
        double[] values = new double[DRAWS];
        for (int i = 0; i < DRAWS; i++) {
            values[i] = random.nextGaussian();
        }
        return values;
    }

    @Test
    void aMillionDrawsPassTheKolmogorovSmirnovTestAgainstTheStandardNormal() {
        NormalDistribution normal = new NormalDistribution(null, 0, 1);
        for (long seed : new long[] {1, 2, 3}) {
            double pValue = new KolmogorovSmirnovTest().kolmogorovSmirnovTest(normal, draws(seed));
            assertThat(pValue).as("seed %d", seed).isGreaterThan(1e-4);
        }
    }

    @Test
    void theTailsAndTheShouldersHoldTheirShare() {
        double[] values = draws(9);
        NormalDistribution normal = new NormalDistribution(null, 0, 1);
        // Beyond the base layer (the tail method), at 3σ, and at 1σ (the wedges of the middle layers).
        for (double bound : new double[] {3.6541528853610088, 3.0, 1.0, 0.25}) {
            long beyond = Arrays.stream(values).filter(v -> Math.abs(v) > bound).count();
            double expected = 2 * normal.cumulativeProbability(-bound) * DRAWS;
            assertThat((double) beyond).as("draws beyond ±%s", bound)
                    .isCloseTo(expected, within(5 * Math.sqrt(expected) + 1));
        }
        long negative = Arrays.stream(values).filter(v -> v < 0).count();
        assertThat((double) negative).isCloseTo(DRAWS / 2.0, within(5 * Math.sqrt(DRAWS / 4.0)));
        assertThat(Arrays.stream(values).allMatch(Double::isFinite)).isTrue();
    }

    @Test
    void theTailBeyondTheBaseLayerHasTheNormalsShape() {
        // Only one draw in 3,900 lands there: the tail's own draws, many of them, show its shape.
        RandomSource random = RandomSource.seeded(4);
        NormalDistribution normal = new NormalDistribution(null, 0, 1);
        double start = NormalZiggurat.TAIL_START;
        double tailMass = normal.cumulativeProbability(-start);
        int n = 200_000;
        double sum = 0;
        int beyondFour = 0;
        for (int i = 0; i < n; i++) {
            double x = NormalZiggurat.tail(random);
            assertThat(x).isGreaterThan(start);
            sum += x;
            beyondFour += x > 4 ? 1 : 0;
        }
        // The mean of the normal beyond a point: its density there over its mass beyond.
        assertThat(sum / n).isCloseTo(normal.density(start) / tailMass, within(0.005));
        double shareBeyondFour = normal.cumulativeProbability(-4) / tailMass;
        assertThat((double) beyondFour).isCloseTo(shareBeyondFour * n, within(5 * Math.sqrt(shareBeyondFour * n)));
    }

    @Test
    void aSeedGivesTheSameDrawsToTheBit() {
        assertThat(draws(5)).isEqualTo(draws(5));
        assertThat(draws(5)[0]).isNotEqualTo(draws(6)[0]);
    }
}
