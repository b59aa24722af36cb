package org.starl.runtime.net;

/**
 * How a {@link SimulatedRadio} treats each datagram, per recipient: it is lost with
 * probability {@code lossProbability}; otherwise it is delivered after {@code delayMs} plus a
 * uniform jitter in {@code [-jitterMs, +jitterMs]} (so datagrams can overtake each other), and
 * with probability {@code duplicateProbability} delivered a second time, with a delay of its
 * own. The same four numbers as a scenario's {@code network} (docs/reference/scenario.md), in
 * the scenario's units: the radio computes every delivery time from these doubles exactly as
 * written, so a scenario's traces depend on them alone.
 *
 * @param delayMs              mean one-way delay in milliseconds, finite and at least 0
 * @param jitterMs             half-width of the uniform jitter, 0..delayMs (a delay is never negative)
 * @param lossProbability      in [0, 1]
 * @param duplicateProbability in [0, 1]
 */
public record NetworkConditions(double delayMs, double jitterMs, double lossProbability,
                                double duplicateProbability) {

    /** Instant, lossless, no duplicates: the default. */
    public static final NetworkConditions IDEAL = new NetworkConditions(0, 0, 0, 0);

    /** Checks the ranges. */
    public NetworkConditions {
        // Written so that NaN fails too.
        if (!(delayMs >= 0 && delayMs < Double.POSITIVE_INFINITY)) {
            throw new IllegalArgumentException("delayMs must be finite and at least 0, was " + delayMs);
        }
        if (!(jitterMs >= 0 && jitterMs <= delayMs)) {
            throw new IllegalArgumentException(
                    "jitterMs must be in 0..delayMs (" + delayMs + "), was " + jitterMs);
        }
        checkProbability("lossProbability", lossProbability);
        checkProbability("duplicateProbability", duplicateProbability);
    }

    private static void checkProbability(String name, double p) {
        if (!(p >= 0 && p <= 1)) {
            throw new IllegalArgumentException(name + " must be in [0, 1], was " + p);
        }
    }
}
