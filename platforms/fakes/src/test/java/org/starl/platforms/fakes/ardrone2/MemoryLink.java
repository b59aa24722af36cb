package org.starl.platforms.fakes.ardrone2;

import java.util.ArrayDeque;
import java.util.Arrays;
import java.util.Deque;
import java.util.function.UnaryOperator;
import org.starl.platforms.ardrone2.driver.DatagramPort;

/**
 * Two {@link DatagramPort}s joined in memory, for single-threaded tests on a manual clock.
 * Datagrams from the first end may be tampered with on the way ({@link #tamper}): dropped
 * (return null), changed, or held back.
 */
final class MemoryLink {
    private final End first = new End(1);
    private final End second = new End(2);

    DatagramPort first() {
        return first;
    }

    DatagramPort second() {
        return second;
    }

    /** Applies {@code change} to every datagram the second end sends towards the first. */
    void tamperTowardsFirst(UnaryOperator<byte[]> change) {
        second.outgoing = change;
    }

    /** Applies {@code change} to every datagram the first end sends towards the second. */
    void tamperTowardsSecond(UnaryOperator<byte[]> change) {
        first.outgoing = change;
    }

    /** Puts {@code datagram} in the first end's inbox, untampered (a late or replayed packet). */
    void deliverToFirst(byte[] datagram) {
        first.inbox.add(datagram.clone());
    }

    /** Puts {@code datagram} in the second end's inbox, untampered. */
    void deliverToSecond(byte[] datagram) {
        second.inbox.add(datagram.clone());
    }

    private final class End implements DatagramPort {
        private final Deque<byte[]> inbox = new ArrayDeque<>();
        private final int port;
        private UnaryOperator<byte[]> outgoing = UnaryOperator.identity();
        private boolean closed;

        End(int port) {
            this.port = port;
        }

        @Override
        public void send(byte[] data, int length) {
            if (closed) {
                return;
            }
            byte[] copy = outgoing.apply(Arrays.copyOf(data, length));
            if (copy != null) {
                (this == first ? second : first).inbox.add(copy);
            }
        }

        @Override
        public int poll(byte[] buffer) {
            byte[] next = inbox.poll();
            if (next == null || closed) {
                return -1;
            }
            int length = Math.min(next.length, buffer.length);
            System.arraycopy(next, 0, buffer, 0, length);
            return length;
        }

        @Override
        public int localPort() {
            return port;
        }

        @Override
        public void close() {
            closed = true;
        }
    }
}
