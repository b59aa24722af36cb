package org.starl.runtime.net;

/**
 * What an {@link InMemoryNetwork} did with the datagrams its endpoints sent, counted per
 * destination (a broadcast to three peers is three datagrams).
 *
 * @param delivered  copies handed to a destination's receiver
 * @param lost       copies the loss model discarded
 * @param duplicated extra copies the duplication model created
 * @param cut        datagrams not sent because the link was partitioned
 */
public record NetworkStats(long delivered, long lost, long duplicated, long cut) {
}
