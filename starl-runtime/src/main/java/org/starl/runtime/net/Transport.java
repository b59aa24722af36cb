package org.starl.runtime.net;

import java.util.function.Consumer;

/**
 * Moves datagrams between the participants of one robot group, by participant id.
 * Implementations: UDP on a robot ({@link UdpTransport}), and the endpoints of a
 * {@link SimulatedRadio}, the radio of robots in one process (the simulator's, and the one the
 * tests and benchmarks run groups on).
 *
 * <p>Delivery is best effort: datagrams may be lost, duplicated, delayed or reordered.
 * Received datagrams are handed to the receiver on the robot's {@link org.starl.runtime.time.Clock},
 * one at a time. A transport never interprets the bytes: authentication and decoding are
 * the {@link Messenger}'s job.
 */
public interface Transport extends AutoCloseable {

    /** This endpoint's participant id. */
    int selfId();

    /** Sends {@code datagram} to participant {@code peerId}. Never blocks for long; drops (and counts) when full. */
    void send(int peerId, byte[] datagram);

    /** Sends {@code datagram} to every other participant. */
    void broadcast(byte[] datagram);

    /** Sets the one receiver of incoming datagrams (replacing any earlier one). */
    void setReceiver(Consumer<byte[]> receiver);

    /** Counters since the transport was created. */
    TransportStats stats();

    /** Stops sending and receiving; further sends are dropped. */
    @Override
    void close();
}
