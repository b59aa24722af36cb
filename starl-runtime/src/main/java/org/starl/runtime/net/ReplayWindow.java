package org.starl.runtime.net;

/**
 * The sequence numbers already accepted from one sender, as in IPsec's anti-replay window
 * (RFC 4303 §3.4.3): the highest sequence seen, and a 64-bit bitmap of which of the
 * {@value #SIZE} sequences ending at it were seen. A sequence is accepted at most once; one
 * at or below {@code highest - 64} is rejected, since the window no longer remembers it.
 *
 * <p>Sequences compare as unsigned 64-bit numbers, so boot epochs up to 2<sup>32</sup>-1
 * seconds (year 2106) keep increasing. Not thread-safe.
 */
public final class ReplayWindow {
    /** How many sequences, ending at the highest one, the window remembers. */
    public static final int SIZE = 64;

    private boolean empty = true;
    private long highest;
    // Bit i set: sequence (highest - i) was accepted. Bit 0 is highest itself.
    private long seen;

    /** Accepts {@code sequence} and remembers it, or returns false if it is a replay or too old. */
    public boolean accept(long sequence) {
        if (empty) {
            empty = false;
            highest = sequence;
            seen = 1L;
            return true;
        }
        if (Long.compareUnsigned(sequence, highest) > 0) {
            long shift = sequence - highest;
            seen = Long.compareUnsigned(shift, SIZE) >= 0 ? 1L : (seen << shift) | 1L;
            highest = sequence;
            return true;
        }
        long age = highest - sequence;
        if (Long.compareUnsigned(age, SIZE) >= 0) {
            return false;
        }
        long bit = 1L << age;
        if ((seen & bit) != 0) {
            return false;
        }
        seen |= bit;
        return true;
    }

    /** The highest sequence accepted so far; meaningless before the first. */
    public long highest() {
        return highest;
    }
}
