package org.starl.runtime.net;

import java.util.ArrayDeque;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Objects;
import java.util.function.Consumer;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.Clock;

/**
 * The radio of robots that run in one process on one {@link Clock}: the simulator's radio
 * ({@code starl sim} builds one per run), and the network on which the runtime's tests and
 * the benchmarks run groups of robots. Each participant joins with {@link #endpoint(int)} and
 * gets a {@link Transport}.
 *
 * <p>Per recipient, a datagram is dropped if the {@link RadioReach} refuses it (the
 * simulator's radio range), if the radio of either end is switched off, or if the recipient is
 * closed; cut if a {@linkplain #partition partition} separates the two; lost with the
 * {@link NetworkConditions}' probability; and otherwise delivered after {@code delay ± jitter}
 * (uniform, so datagrams reorder), and with the duplication probability delivered a second
 * time with a delay of its own. Delivery times are rounded to {@link #DELIVERY_TICK_MICROS}
 * after the send, and one event of the clock delivers everything due at the same time, in the
 * order it was sent: a broadcast to a thousand robots is tens of events, not a thousand.
 *
 * <p>Every random draw comes from the given {@link RandomSource}, in the order of the sends
 * and, for a broadcast, of the recipients (id order, or the reach rule's order): per recipient
 * one draw for loss; if it is not lost, one for the delay when there is jitter, one for
 * duplication when its probability is above 0, and one for the duplicate's delay. So the same
 * seed and the same sends give the same deliveries, and a simulated run's trace depends on
 * this order (change it and every trace changes).
 *
 * <p>The network copies a datagram once when it is sent (so a sender may reuse its array) and
 * hands that one copy to every recipient: receivers must not change it. The simulator's robots
 * rely on this to verify a broadcast's tag once ({@link TagMemo}).
 *
 * <p>Not thread-safe: use it, and its endpoints, only on the clock's thread.
 */
public final class SimulatedRadio {
    /** Delivery times are multiples of this after the send: 0.1 ms, small beside any delay a scenario sets. */
    public static final long DELIVERY_TICK_MICROS = 100;
    private static final int NO_KIND = -1;

    private final Clock clock;
    private final RandomSource random;
    /** Null: every endpoint reaches every other. */
    private final RadioReach reach;
    /** By participant id; null where no one joined. Grown as participants join. */
    private Endpoint[] endpoints = new Endpoint[8];
    /** One more than the highest id that joined: broadcasts look no further. */
    private int idLimit;
    /** Deliveries waiting, by due time: see {@link #scheduleDelivery}. */
    private final HashMap<Long, ArrayDeque<Delivery>> dueAt = new HashMap<>();
    private NetworkConditions conditions = NetworkConditions.IDEAL;
    /** Each participant's group while a partition holds ({@code -1}: in none), else null. */
    private int[] partitionGroup;

    private long sent;
    private long delivered;
    private long lost;
    private long cut;
    private long dropped;
    private long duplicated;
    private long inFlight;
    /** In flight by the byte that is a frame's message kind. */
    private final long[] inFlightByKind = new long[256];

    /** A radio in which every endpoint reaches every other, under {@link NetworkConditions#IDEAL} conditions. */
    public SimulatedRadio(Clock clock, RandomSource random) {
        this.clock = Objects.requireNonNull(clock, "clock");
        this.random = Objects.requireNonNull(random, "random");
        this.reach = null;
    }

    /** A radio whose datagrams reach only whom {@code reach} allows, under {@link NetworkConditions#IDEAL} conditions. */
    public SimulatedRadio(Clock clock, RandomSource random, RadioReach reach) {
        this.clock = Objects.requireNonNull(clock, "clock");
        this.random = Objects.requireNonNull(random, "random");
        this.reach = Objects.requireNonNull(reach, "reach");
    }

    /**
     * Joins participant {@code id} (0..{@value FrameCodec#MAX_PARTICIPANT_ID}) to the radio.
     * An id whose endpoint was closed may join again, as a restarted robot does; datagrams
     * still in flight to it reach the new endpoint.
     *
     * @throws IllegalArgumentException if {@code id} is out of range or already has an open endpoint
     */
    public Transport endpoint(int id) {
        if (id < 0 || id > FrameCodec.MAX_PARTICIPANT_ID) {
            throw new IllegalArgumentException(
                    "participant id must be in 0.." + FrameCodec.MAX_PARTICIPANT_ID + ", was " + id);
        }
        Endpoint existing = endpointOrNull(id);
        if (existing != null && !existing.closed) {
            throw new IllegalArgumentException("participant " + id + " already has an open endpoint");
        }
        if (id >= endpoints.length) {
            endpoints = Arrays.copyOf(endpoints, Math.max(id + 1, 2 * endpoints.length));
        }
        Endpoint endpoint = new Endpoint(id);
        endpoints[id] = endpoint;
        idLimit = Math.max(idLimit, id + 1);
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
     * Cuts the radio into {@code groups} (lists of participant ids): from now on datagrams
     * between participants of different groups are cut, and a participant in no group is cut
     * off from all, until {@link #heal()}. Datagrams in flight still arrive. A new partition
     * replaces the one in force.
     *
     * @throws IllegalArgumentException if an id is out of range
     */
    public void partition(List<List<Integer>> groups) {
        int size = idLimit;
        for (List<Integer> group : groups) {
            for (int id : group) {
                if (id < 0 || id > FrameCodec.MAX_PARTICIPANT_ID) {
                    throw new IllegalArgumentException("partition: no participant id " + id);
                }
                size = Math.max(size, id + 1);
            }
        }
        int[] groupOf = new int[size];
        Arrays.fill(groupOf, -1);
        for (int g = 0; g < groups.size(); g++) {
            for (int id : groups.get(g)) {
                groupOf[id] = g;
            }
        }
        partitionGroup = groupOf;
    }

    /** Ends the partition in force, if any. */
    public void heal() {
        partitionGroup = null;
    }

    /** True if a partition in force cuts {@code a} off from {@code b}. */
    public boolean isCut(int a, int b) {
        int[] groups = partitionGroup;
        if (groups == null) {
            return false;
        }
        int groupA = a >= 0 && a < groups.length ? groups[a] : -1;
        int groupB = b >= 0 && b < groups.length ? groups[b] : -1;
        // A participant in no group of a partition is cut off from every group.
        return groupA != groupB || groupA < 0;
    }

    /**
     * Switches participant {@code id}'s radio off or back on: while it is off, what it sends and
     * what is sent to it is dropped, and so is what reaches it while off. Unlike
     * {@link Transport#close()}, it can come back on.
     *
     * @throws IllegalArgumentException if {@code id} never joined
     */
    public void setRadio(int id, boolean on) {
        joined(id).radioOff = !on;
    }

    /** True unless participant {@code id}'s radio is switched off (closing an endpoint does not switch it). */
    public boolean radioOn(int id) {
        return !joined(id).radioOff;
    }

    /** The radio's counters so far. */
    public NetworkStats stats() {
        return new NetworkStats(sent, delivered, lost, cut, dropped, duplicated);
    }

    /** Datagrams sent and not yet due. */
    public long inFlight() {
        return inFlight;
    }

    /**
     * Frames of {@code kind} sent and not yet due, by a frame's kind byte (docs/wire-format.md):
     * the simulator's stop rule waits for shared-memory updates in flight.
     */
    public long inFlight(MessageKind kind) {
        return inFlightByKind[kind.code() & 0xFF];
    }

    private Endpoint endpointOrNull(int id) {
        return id >= 0 && id < idLimit ? endpoints[id] : null;
    }

    private Endpoint joined(int id) {
        Endpoint endpoint = endpointOrNull(id);
        if (endpoint == null) {
            throw new IllegalArgumentException("participant " + id + " never joined the radio");
        }
        return endpoint;
    }

    private void send(Endpoint from, int toId, byte[] datagram) {
        Endpoint to = endpointOrNull(toId);
        if (from.closed || to == null || toId == from.id || datagram.length > FrameCodec.MAX_DATAGRAM_BYTES) {
            from.dropped++;
            return;
        }
        if (reach != null && !reach.reaches(from.id, toId)) {
            from.sent++;
            sent++;
            dropped++;
            return;
        }
        transmit(from, to, datagram.clone());
    }

    private void broadcast(Endpoint from, byte[] datagram) {
        if (from.closed || datagram.length > FrameCodec.MAX_DATAGRAM_BYTES) {
            from.dropped++;
            return;
        }
        byte[] copy = datagram.clone();
        if (reach == null) {
            for (int toId = 0; toId < idLimit; toId++) {
                Endpoint to = endpoints[toId];
                if (to != null && toId != from.id) {
                    transmit(from, to, copy);
                }
            }
        } else {
            reach.forEachReached(from.id, toId -> {
                Endpoint to = endpointOrNull(toId);
                if (to != null && toId != from.id) {
                    transmit(from, to, copy);
                }
            });
        }
    }

    /** One recipient's fate. The draws, and their order, are the contract of the class comment. */
    private void transmit(Endpoint from, Endpoint to, byte[] datagram) {
        from.sent++;
        sent++;
        if (to.closed || to.radioOff) {
            to.dropped++;
            dropped++;
            return;
        }
        if (from.radioOff) {
            dropped++;
            return;
        }
        if (isCut(from.id, to.id)) {
            cut++;
            return;
        }
        NetworkConditions now = conditions;
        if (random.chance(now.lossProbability())) {
            lost++;
            return;
        }
        scheduleDelivery(to.id, datagram, now);
        if (now.duplicateProbability() > 0 && random.chance(now.duplicateProbability())) {
            duplicated++;
            scheduleDelivery(to.id, datagram, now);
        }
    }

    private void scheduleDelivery(int toId, byte[] datagram, NetworkConditions now) {
        double delayMs = now.delayMs() + (now.jitterMs() > 0 ? random.nextDouble(-now.jitterMs(), now.jitterMs()) : 0);
        inFlight++;
        int kind = datagram.length > 3 ? datagram[3] & 0xFF : NO_KIND;
        if (kind != NO_KIND) {
            inFlightByKind[kind]++;
        }
        // Delivery times are rounded to a tick, and one event delivers everything due at a tick,
        // in the order it was sent: a broadcast to a thousand robots is tens of events, not a
        // thousand, and the clock's queue stays small.
        long due = clock.nowMicros() + Math.round(delayMs * 1000 / DELIVERY_TICK_MICROS) * DELIVERY_TICK_MICROS;
        ArrayDeque<Delivery> bucket = dueAt.get(due);
        if (bucket == null) {
            bucket = new ArrayDeque<>();
            dueAt.put(due, bucket);
            clock.schedule(due - clock.nowMicros(), () -> deliverDue(due));
        }
        bucket.add(new Delivery(toId, datagram, kind));
    }

    /** A datagram on its way to participant {@code toId}; {@code kind} its frame's kind byte. */
    private record Delivery(int toId, byte[] datagram, int kind) {
    }

    private void deliverDue(long due) {
        ArrayDeque<Delivery> bucket = dueAt.remove(due);
        for (Delivery delivery : bucket) {
            inFlight--;
            if (delivery.kind() != NO_KIND) {
                inFlightByKind[delivery.kind()]--;
            }
            // Looked up on arrival: a robot that restarted in the meantime receives it, as on a real network.
            Endpoint target = endpoints[delivery.toId()];
            Consumer<byte[]> receiver = target.receiver;
            if (target.closed || target.radioOff || receiver == null) {
                target.dropped++;
                dropped++;
                continue;
            }
            target.received++;
            delivered++;
            receiver.accept(delivery.datagram());
        }
    }

    private final class Endpoint implements Transport {
        final int id;
        Consumer<byte[]> receiver;
        boolean closed;
        /** Switched off with {@link #setRadio}; unlike {@code closed}, it can come back on. */
        boolean radioOff;
        // Plain counters: an endpoint lives on the clock's thread.
        long sent;
        long received;
        long dropped;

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
            SimulatedRadio.this.send(this, peerId, datagram);
        }

        @Override
        public void broadcast(byte[] datagram) {
            Objects.requireNonNull(datagram, "datagram");
            SimulatedRadio.this.broadcast(this, datagram);
        }

        @Override
        public void setReceiver(Consumer<byte[]> receiver) {
            this.receiver = receiver;
        }

        @Override
        public TransportStats stats() {
            return new TransportStats(sent, received, dropped);
        }

        @Override
        public void close() {
            closed = true;
        }
    }
}
