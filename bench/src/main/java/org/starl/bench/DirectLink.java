package org.starl.bench;

import java.util.function.Consumer;
import org.starl.runtime.net.Transport;
import org.starl.runtime.net.TransportStats;

/**
 * Two transports wired back to back: what one sends the other receives at once, on the
 * caller's thread. Isolates encoding and decoding from any network for the codec benchmark.
 */
final class DirectLink {
    private final End first = new End(0);
    private final End second = new End(1);
    private int lastDatagramBytes;

    DirectLink() {
        first.peer = second;
        second.peer = first;
    }

    Transport first() {
        return first;
    }

    Transport second() {
        return second;
    }

    /** Size of the last datagram sent either way. */
    int lastDatagramBytes() {
        return lastDatagramBytes;
    }

    private final class End implements Transport {
        final int id;
        End peer;
        Consumer<byte[]> receiver = bytes -> { };
        long sent;

        End(int id) {
            this.id = id;
        }

        @Override
        public int selfId() {
            return id;
        }

        @Override
        public void send(int peerId, byte[] datagram) {
            broadcast(datagram);
        }

        @Override
        public void broadcast(byte[] datagram) {
            sent++;
            lastDatagramBytes = datagram.length;
            peer.receiver.accept(datagram);
        }

        @Override
        public void setReceiver(Consumer<byte[]> newReceiver) {
            receiver = newReceiver;
        }

        @Override
        public TransportStats stats() {
            return new TransportStats(sent, peer.sent, 0);
        }

        @Override
        public void close() {
        }
    }
}
