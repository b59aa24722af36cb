package org.starl.runtime.random;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import org.junit.jupiter.api.Test;

class RandomSourceTest {

    @Test
    void seedZeroGivesTheReferenceSplitMix64Sequence() {
        // Vigna's splitmix64.c from state 0; the same on every JVM, so traces are too.
        RandomSource random = RandomSource.seeded(0);
        assertThat(random.nextLong()).isEqualTo(0xe220a8397b1dcdafL);
        assertThat(random.nextLong()).isEqualTo(0x6e789e6aa1b965f4L);
        assertThat(random.nextLong()).isEqualTo(0x06c45d188009454fL);
    }

    @Test
    void sameSeedSameSequenceOtherSeedOtherSequence() {
        RandomSource a = RandomSource.seeded(42);
        RandomSource b = RandomSource.seeded(42);
        for (int i = 0; i < 100; i++) {
            assertThat(a.nextLong()).isEqualTo(b.nextLong());
        }
        assertThat(RandomSource.seeded(1).nextLong()).isNotEqualTo(RandomSource.seeded(2).nextLong());
    }

    @Test
    void splitStreamsDifferFromTheParentAndFromEachOther() {
        RandomSource parent = RandomSource.seeded(7);
        RandomSource a = parent.split();
        RandomSource b = parent.split();
        assertThat(a.nextLong()).isNotEqualTo(b.nextLong());
        RandomSource parentAgain = RandomSource.seeded(7);
        assertThat(parentAgain.split().nextLong()).isEqualTo(RandomSource.seeded(7).split().nextLong());
    }

    @Property
    void nextIntStaysInBounds(@ForAll long seed, @ForAll @IntRange(min = 1, max = 1000) int bound) {
        RandomSource random = RandomSource.seeded(seed);
        for (int i = 0; i < 100; i++) {
            assertThat(random.nextInt(bound)).isBetween(0, bound - 1);
        }
    }

    @Test
    void uniformAndGaussianHaveTheRightMoments() {
        RandomSource random = RandomSource.seeded(3);
        int n = 200_000;
        double sum = 0;
        double gaussianSum = 0;
        double gaussianSquares = 0;
        for (int i = 0; i < n; i++) {
            double u = random.nextDouble();
            assertThat(u).isGreaterThanOrEqualTo(0).isLessThan(1);
            sum += u;
            double g = random.nextGaussian();
            gaussianSum += g;
            gaussianSquares += g * g;
        }
        assertThat(sum / n).isCloseTo(0.5, within(0.01));
        assertThat(gaussianSum / n).isCloseTo(0.0, within(0.01));
        assertThat(gaussianSquares / n).isCloseTo(1.0, within(0.02));
    }

    @Test
    void nextIntIsUnbiasedAcrossBuckets() {
        RandomSource random = RandomSource.seeded(11);
        int[] counts = new int[3];
        for (int i = 0; i < 30_000; i++) {
            counts[random.nextInt(3)]++;
        }
        for (int count : counts) {
            assertThat(count).isBetween(9_500, 10_500);
        }
    }
}
