package org.starl.runtime.net;

/**
 * How an {@link InMemoryNetwork} treats each datagram: it is lost with probability
 * {@code lossProbability}, otherwise delivered after {@code delayMicros} plus a uniform
 * jitter in {@code [-jitterMicros, +jitterMicros]} (so datagrams can overtake each other),
 * and with probability {@code duplicateProbability} a second copy travels too (with its own
 * loss and delay draws).
 *
 * @param delayMicros          mean one-way delay, at least 0
 * @param jitterMicros         half-width of the uniform jitter, 0..delayMicros (a delay is never negative)
 * @param lossProbability      in [0, 1]
 * @param duplicateProbability in [0, 1]
 */
public record NetworkConditions(long delayMicros, long jitterMicros, double lossProbability,
                                double duplicateProbability) {

    /** Instant, lossless, no duplicates: the default. */
    public static final NetworkConditions IDEAL = new NetworkConditions(0, 0, 0, 0);

    /** Checks the ranges. */
    public NetworkConditions {
        if (delayMicros < 0) {
            throw new IllegalArgumentException("delayMicros must be at least 0, was " + delayMicros);
        }
        if (jitterMicros < 0 || jitterMicros > delayMicros) {
            throw new IllegalArgumentException(
                    "jitterMicros must be in 0..delayMicros (" + delayMicros + "), was " + jitterMicros);
        }
        checkProbability("lossProbability", lossProbability);
        checkProbability("duplicateProbability", duplicateProbability);
    }

    private static void checkProbability(String name, double p) {
        // Written so that NaN fails too.
        if (!(p >= 0 && p <= 1)) {
            throw new IllegalArgumentException(name + " must be in [0, 1], was " + p);
        }
    }
}
