package org.starl.runtime.net;

import java.util.HashSet;
import java.util.Objects;
import java.util.Set;
import java.util.SortedMap;
import java.util.TreeMap;
import java.util.function.Consumer;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.Clock;

/**
 * A network of {@link Transport} endpoints in one process, for tests and tools: every
 * datagram becomes a delivery event on the shared {@link Clock}, after a delay, and may be
 * lost, duplicated or cut off by a partition according to {@link NetworkConditions} that can
 * change at any time. Every random draw comes from the given {@link RandomSource}, in the
 * order of the sends, so the same seed and the same sends give the same deliveries.
 *
 * <p>Not thread-safe: use it, and its endpoints, only on the clock's thread.
 */
public final class InMemoryNetwork {
    private final Clock clock;
    private final RandomSource random;
    // Sorted so that a broadcast visits peers, and draws randomness, in id order.
    private final SortedMap<Integer, Endpoint> endpoints = new TreeMap<>();
    private final Set<Long> cutLinks = new HashSet<>();
    private NetworkConditions conditions = NetworkConditions.IDEAL;
    private long delivered;
    private long lost;
    private long duplicated;
    private long cut;

    /** An empty network under {@link NetworkConditions#IDEAL} conditions. */
    public InMemoryNetwork(Clock clock, RandomSource random) {
        this.clock = Objects.requireNonNull(clock, "clock");
        this.random = Objects.requireNonNull(random, "random");
    }

    /**
     * Joins participant {@code id} to the network. An id whose endpoint was closed may join
     * again, as a restarted robot does; datagrams still in flight to it reach the new endpoint.
     *
     * @throws IllegalArgumentException if {@code id} already has an open endpoint
     */
    public Transport endpoint(int id) {
        Endpoint existing = endpoints.get(id);
        if (existing != null && !existing.closed) {
            throw new IllegalArgumentException("participant " + id + " already has an open endpoint");
        }
        Endpoint endpoint = new Endpoint(id);
        endpoints.put(id, endpoint);
        return endpoint;
    }

    /** Applies {@code conditions} to datagrams sent from now on; those in flight keep their fate. */
    public void setConditions(NetworkConditions conditions) {
        this.conditions = Objects.requireNonNull(conditions, "conditions");
    }

    /** The conditions in force. */
    public NetworkConditions conditions() {
        return conditions;
    }

    /**
     * Cuts ({@code partitioned = true}) or restores the link between {@code a} and {@code b}, in
     * both directions. Datagrams already in flight still arrive.
     */
    public void setPartitioned(int a, int b, boolean partitioned) {
        if (partitioned) {
            cutLinks.add(linkKey(a, b));
        } else {
            cutLinks.remove(linkKey(a, b));
        }
    }

    /** True if the link between {@code a} and {@code b} is cut. */
    public boolean isPartitioned(int a, int b) {
        return cutLinks.contains(linkKey(a, b));
    }

    /** The network's counters so far. */
    public NetworkStats stats() {
        return new NetworkStats(delivered, lost, duplicated, cut);
    }

    private static long linkKey(int a, int b) {
        return ((long) Math.min(a, b) << 32) | (Math.max(a, b) & 0xFFFF_FFFFL);
    }

    private void transmit(Endpoint from, int toId, byte[] datagram) {
        Endpoint to = endpoints.get(toId);
        if (to == null || from.closed || datagram.length > FrameCodec.MAX_DATAGRAM_BYTES) {
            from.counters.dropped();
            return;
        }
        from.counters.sent();
        if (isPartitioned(from.id, toId)) {
            cut++;
            return;
        }
        NetworkConditions now = conditions;
        boolean duplicate = random.chance(now.duplicateProbability());
        if (duplicate) {
            duplicated++;
        }
        for (int copy = duplicate ? 2 : 1; copy > 0; copy--) {
            if (random.chance(now.lossProbability())) {
                lost++;
                continue;
            }
            // Each receiver gets its own array, so no receiver can alter what another sees.
            byte[] bytes = datagram.clone();
            // Looked up on arrival: a robot that restarted in the meantime receives it, as on a real network.
            clock.schedule(drawDelayMicros(now), () -> endpoints.get(toId).deliver(bytes));
        }
    }

    private long drawDelayMicros(NetworkConditions now) {
        long jitter = now.jitterMicros();
        // Uniform over the 2 * jitter + 1 whole microseconds of [-jitter, +jitter].
        long offset = (long) Math.floor(random.nextDouble() * (2 * jitter + 1)) - jitter;
        return now.delayMicros() + offset;
    }

    private final class Endpoint implements Transport {
        final int id;
        final TransportCounters counters = new TransportCounters();
        Consumer<byte[]> receiver;
        boolean closed;

        Endpoint(int id) {
            this.id = id;
        }

        @Override
        public int selfId() {
            return id;
        }

        @Override
        public void send(int peerId, byte[] datagram) {
            Objects.requireNonNull(datagram, "datagram");
            transmit(this, peerId, datagram);
        }

        @Override
        public void broadcast(byte[] datagram) {
            Objects.requireNonNull(datagram, "datagram");
            for (int peerId : endpoints.keySet()) {
                if (peerId != id) {
                    transmit(this, peerId, datagram);
                }
            }
        }

        @Override
        public void setReceiver(Consumer<byte[]> receiver) {
            this.receiver = receiver;
        }

        @Override
        public TransportStats stats() {
            return counters.snapshot();
        }

        @Override
        public void close() {
            closed = true;
        }

        void deliver(byte[] datagram) {
            Consumer<byte[]> target = receiver;
            if (closed || target == null) {
                counters.dropped();
                return;
            }
            counters.received();
            delivered++;
            target.accept(datagram);
        }
    }
}
