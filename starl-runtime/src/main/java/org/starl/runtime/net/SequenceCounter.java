package org.starl.runtime.net;

/**
 * A sender's sequence numbers: {@code (bootEpoch << 32) | counter}, the counter starting at 1.
 * A robot that restarts with a later boot epoch (seconds since the Unix epoch on hardware)
 * continues above every sequence it sent before, so its peers' replay windows accept it.
 */
final class SequenceCounter {
    /** Boot epochs fill the upper 32 bits of the sequence. */
    static final long MAX_BOOT_EPOCH = 0xFFFF_FFFFL;

    private long next;

    SequenceCounter(long bootEpoch) {
        if (bootEpoch < 0 || bootEpoch > MAX_BOOT_EPOCH) {
            throw new IllegalArgumentException("bootEpoch must be in 0.." + MAX_BOOT_EPOCH + ", was " + bootEpoch);
        }
        this.next = (bootEpoch << 32) | 1L;
    }

    /**
     * The next sequence. After 2<sup>32</sup>-1 sends the counter carries into the epoch bits:
     * sequences stay unique and increasing within the run.
     */
    long next() {
        return next++;
    }
}
