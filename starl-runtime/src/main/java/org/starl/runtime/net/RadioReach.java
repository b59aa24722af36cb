package org.starl.runtime.net;

import java.util.function.IntConsumer;

/**
 * Which participants of a {@link SimulatedRadio} a datagram can reach at the moment it is
 * sent. The simulator's rule is its radio range, answered from the robots' true positions; a
 * radio built without one reaches every endpoint.
 *
 * <p>The two methods must agree: {@link #forEachReached} visits the participants for which
 * {@link #reaches} is true. It may leave out those that could not hear anyway (the simulator's
 * leaves out crashed robots); a broadcast then does not count them as sent.
 *
 * <p>While the radio holds sends ({@link SimulatedRadio#holdSends()}), {@link #reaches} is also
 * asked as a unicast is sent, on the sender's thread, side by side with other senders: it must
 * then only read, and give the answer it will give at the release that follows (the simulator
 * moves its robots, and crashes them, only between releases). A unicast out of reach is so
 * dropped without being held; it is counted at the release, as before.
 */
public interface RadioReach {

    /** True if a datagram that {@code from} sends now can reach {@code to}. */
    boolean reaches(int from, int to);

    /**
     * Hands {@code visitor} every participant other than {@code from} that a broadcast by
     * {@code from} reaches now, each once. The radio draws each recipient's fate in this order,
     * so the order must be deterministic.
     */
    void forEachReached(int from, IntConsumer visitor);
}
