package org.starl.runtime.net;

/**
 * What a {@link SimulatedRadio} did with the datagrams its open endpoints sent, counted per
 * recipient (a broadcast heard by three robots is three datagrams). Every datagram sent ends
 * as exactly one of delivered, lost, cut or dropped, or is still in flight; a duplicate adds
 * one to {@code duplicated} and then ends the same way.
 *
 * @param sent       datagrams sent, per recipient
 * @param delivered  copies handed to a recipient's receiver
 * @param lost       datagrams the loss model discarded
 * @param cut        datagrams a partition kept apart
 * @param dropped    datagrams no one could hear: out of reach, a radio switched off at either
 *                   end, or a recipient closed (or without a receiver) when sent or when due
 * @param duplicated extra copies the duplication model created
 */
public record NetworkStats(long sent, long delivered, long lost, long cut, long dropped, long duplicated) {

    /** Every datagram that did not arrive: lost, cut or dropped. */
    public long undelivered() {
        return lost + cut + dropped;
    }
}
