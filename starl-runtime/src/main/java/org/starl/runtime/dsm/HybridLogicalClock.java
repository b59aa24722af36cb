package org.starl.runtime.dsm;

/**
 * A hybrid logical clock (Kulkarni et al., "Logical Physical Clocks", OPODIS 2014):
 * timestamps that follow physical time where clocks agree and never go backwards or fall
 * behind a timestamp this robot has seen. A timestamp packs physical milliseconds in the
 * high 48 bits and a logical counter in the low 16.
 */
final class HybridLogicalClock {
    private static final int LOGICAL_BITS = 16;
    private static final long LOGICAL_MASK = (1L << LOGICAL_BITS) - 1;

    private long last;

    /** A timestamp for a local write at physical time {@code physicalMillis}, above every one seen. */
    long tick(long physicalMillis) {
        long physical = physicalMillis << LOGICAL_BITS;
        // Past 65,535 writes in one millisecond the counter carries into the physical part,
        // which stays monotonic and merely runs ahead of the wall by a millisecond.
        last = physical > last ? physical : last + 1;
        return last;
    }

    /** Takes note of a timestamp received from another robot. */
    void observe(long remote) {
        if (remote > last) {
            last = remote;
        }
    }

    /** The physical milliseconds of a timestamp. */
    static long physicalMillis(long timestamp) {
        return timestamp >>> LOGICAL_BITS;
    }
}
