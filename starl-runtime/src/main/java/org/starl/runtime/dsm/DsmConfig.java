package org.starl.runtime.dsm;

/**
 * Settings of the shared memory.
 *
 * @param antiEntropyPeriodMicros how often this robot sends a digest to a random peer
 * @param maxPayloadBytes         the largest message payload the channel carries
 * @param versionEpoch            the high 32 bits of this robot's first sw version: seconds since
 *                                the Unix epoch at start on a robot (so a restarted robot's writes
 *                                are newer than its earlier life's), 0 in simulation
 */
public record DsmConfig(long antiEntropyPeriodMicros, int maxPayloadBytes, long versionEpoch) {

    /** 200 ms anti-entropy, 1364-byte payloads (a 1400-byte datagram), epoch 0. */
    public static final DsmConfig DEFAULT = new DsmConfig(200_000, 1364, 0);

    /** Checks the ranges. */
    public DsmConfig {
        if (antiEntropyPeriodMicros <= 0) {
            throw new IllegalArgumentException("antiEntropyPeriodMicros must be positive");
        }
        if (maxPayloadBytes < 128) {
            throw new IllegalArgumentException("maxPayloadBytes must be at least 128, was " + maxPayloadBytes);
        }
        if (versionEpoch < 0 || versionEpoch > 0x7FFF_FFFFL) {
            throw new IllegalArgumentException("versionEpoch must be in 0..2^31-1");
        }
    }

    /** The same settings with another epoch. */
    public DsmConfig withVersionEpoch(long epoch) {
        return new DsmConfig(antiEntropyPeriodMicros, maxPayloadBytes, epoch);
    }
}
