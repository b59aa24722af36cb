package org.starl.runtime.net;

/**
 * Counters of a {@link Transport}: datagrams handed to the network, datagrams received and
 * passed on, and datagrams dropped by the transport itself (full buffer, too large, closed).
 */
public record TransportStats(long sent, long received, long dropped) {
}
