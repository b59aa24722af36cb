package org.starl.runtime.net;

import static org.assertj.core.api.Assertions.assertThat;

import java.math.BigInteger;
import java.util.ArrayList;
import java.util.Collections;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import net.jqwik.api.Assume;
import net.jqwik.api.Example;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import net.jqwik.api.constraints.Size;
import net.jqwik.api.constraints.UniqueElements;
import org.starl.runtime.random.RandomSource;

class ReplayWindowPropertyTest {

    /**
     * Sequences base, base+1, ..., base+n-1 (n at most the window), each several times, in
     * any order: each is accepted exactly once, whatever the order.
     */
    @Property
    void eachSequenceOfAShuffleWithDuplicatesIsAcceptedExactlyOnce(
            @ForAll long base, @ForAll @IntRange(min = 1, max = ReplayWindow.SIZE) int n,
            @ForAll @IntRange(min = 1, max = 4) int copies, @ForAll long shuffleSeed) {
        // Sequences are unsigned and never wrap (2^32 boot epochs of 2^32 messages); keep the range below 2^64.
        Assume.that(Long.compareUnsigned(base, base + n - 1) <= 0);
        List<Long> arrivals = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            for (int c = 0; c < copies; c++) {
                arrivals.add(base + i);
            }
        }
        shuffle(arrivals, RandomSource.seeded(shuffleSeed));
        ReplayWindow window = new ReplayWindow();
        List<Long> accepted = new ArrayList<>();

        for (long sequence : arrivals) {
            if (window.accept(sequence)) {
                accepted.add(sequence);
            }
        }

        assertThat(accepted).hasSize(n).doesNotHaveDuplicates();
    }

    /** Fisher-Yates, drawing from the project's seeded source. */
    private static void shuffle(List<Long> list, RandomSource random) {
        for (int i = list.size() - 1; i > 0; i--) {
            Collections.swap(list, i, random.nextInt(i + 1));
        }
    }

    /**
     * Against a model written the slow way: a set of what was accepted and the highest so far,
     * over unsigned values as BigIntegers. The window accepts exactly what the model accepts.
     */
    @Property
    void theWindowBehavesLikeASetBoundedBelowByTheHighestMinusTheWindow(
            @ForAll long base, @ForAll @Size(max = 300) List<@IntRange(min = 0, max = 400) Integer> offsets) {
        // Bases whose offsets wrap past 2^64 - 1 would not keep the offsets' order.
        Assume.that(Long.compareUnsigned(base, base + 400) < 0);
        ReplayWindow window = new ReplayWindow();
        Set<BigInteger> seen = new HashSet<>();
        BigInteger highest = null;
        for (int offset : offsets) {
            long sequence = base + offset;
            BigInteger value = new BigInteger(Long.toUnsignedString(sequence));
            boolean expected = !seen.contains(value)
                    && (highest == null || value.compareTo(highest.subtract(BigInteger.valueOf(ReplayWindow.SIZE))) > 0);

            assertThat(window.accept(sequence)).as("sequence %s after highest %s", value, highest).isEqualTo(expected);

            if (expected) {
                seen.add(value);
                highest = highest == null || value.compareTo(highest) > 0 ? value : highest;
            }
        }
    }

    @Property
    void distinctIncreasingSequencesAreAllAccepted(@ForAll @UniqueElements @Size(max = 100) List<Long> sequences) {
        List<Long> sorted = new ArrayList<>(sequences);
        sorted.sort(Long::compareUnsigned);
        ReplayWindow window = new ReplayWindow();
        for (long sequence : sorted) {
            assertThat(window.accept(sequence)).isTrue();
        }
    }

    @Example
    void unsignedOrderLetsBootEpochsPastTheSignBitIncrease() {
        ReplayWindow window = new ReplayWindow();
        long before2038 = (0x7FFF_FFFFL << 32) | 5;
        long after2038 = (0x8000_0000L << 32) | 1;
        assertThat(window.accept(before2038)).isTrue();
        assertThat(window.accept(after2038)).isTrue();
        assertThat(window.highest()).isEqualTo(after2038);
        assertThat(window.accept(before2038 + 1)).as("far below the new highest").isFalse();
    }

    @Example
    void theWindowRemembersTheSixtyFourSequencesEndingAtTheHighest() {
        ReplayWindow window = new ReplayWindow();
        assertThat(window.accept(1000)).isTrue();
        assertThat(window.accept(936)).as("highest - 64").isFalse();
        assertThat(window.accept(937)).as("highest - 63").isTrue();
        assertThat(window.accept(937)).isFalse();
        assertThat(window.accept(1064)).as("moves the window by 64").isTrue();
        assertThat(window.accept(1000)).as("now highest - 64").isFalse();
        assertThat(window.accept(1001)).isTrue();
        assertThat(window.accept(1_000_000)).isTrue();
        assertThat(window.accept(999_999)).isTrue();
        assertThat(window.accept(1_000_000)).isFalse();
    }
}
