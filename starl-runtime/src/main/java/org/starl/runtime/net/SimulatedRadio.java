package org.starl.runtime.net;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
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
 * <p>Deliveries are events of the recipient's clock: the radio's own, or the clock an endpoint
 * joined with ({@link #endpoint(int, Clock)}), as the simulator gives each robot a queue of its
 * own. One event of a clock delivers everything due at one tick to the endpoints on it.
 *
 * <p>Held sends ({@link #holdSends()}): the simulator runs robots side by side on several
 * threads between two instants at which they can affect each other. While sends are held, an
 * endpoint only notes what it sends and when (on its own clock), touching nothing shared
 * (a unicast the {@link RadioReach} refuses is only counted, to be added up at the release);
 * {@link #releaseHeldSends()} then transmits them all, ordered by send time, sender id and the
 * sender's own order, exactly as if they had been sent one after another in that order. So the
 * draws, and every delivery, do not depend on how the robots were spread over threads.
 *
 * <p>Not thread-safe, with two exceptions: while sends are held, each endpoint may be used on a
 * thread of its own (its sends and the deliveries to it on its clock), provided the radio itself
 * (conditions, partitions, counters, release) is used only when no endpoint is; and a release
 * may queue each clock's deliveries on a thread of its own
 * ({@link #releaseHeldSends(Spread)}).
 */
public final class SimulatedRadio {
    /** Delivery times are multiples of this after the send: 0.1 ms, small beside any delay a scenario sets. */
    public static final long DELIVERY_TICK_MICROS = 100;
    private static final int NO_KIND = -1;
    private static final int KIND_COUNT = MessageKind.values().length;

    private final Clock clock;
    private final RandomSource random;
    /** Null: every endpoint reaches every other. */
    private final RadioReach reach;
    /** By participant id; null where no one joined. Grown as participants join. */
    private Endpoint[] endpoints = new Endpoint[8];
    /** One more than the highest id that joined: broadcasts look no further. */
    private int idLimit;
    /**
     * By participant id: whether its endpoint held a send since the last release. Each endpoint
     * sets its own entry (endpoints on different threads, different entries), so that a release
     * looks at the senders alone: at 10,000 robots, looking into every endpoint after every
     * window was half of the release's 7% of a patrol's samples.
     */
    private boolean[] heldSince = new boolean[8];
    private NetworkConditions conditions = NetworkConditions.IDEAL;
    /** Each participant's group while a partition holds ({@code -1}: in none), else null. */
    private int[] partitionGroup;

    private long sent;
    private long lost;
    private long cut;
    /** Dropped as sent; those dropped on arrival are the endpoints' own counts. */
    private long droppedAtSend;
    private long duplicated;
    /** Deliveries scheduled so far; those in flight are these less the endpoints' arrivals. */
    private long scheduled;
    /** Scheduled by {@link MessageKind} ordinal. */
    private final long[] scheduledByKind = new long[KIND_COUNT];
    /** The delivery queue of each clock endpoints joined with. */
    private final Map<Clock, Deliveries> deliveriesByClock = new IdentityHashMap<>();
    /** Endpoints replaced by a participant joining again: their counters still count, and they may hold sends. */
    private final List<Endpoint> replaced = new ArrayList<>();
    /** The sends of one release, kept from one to the next: the simulator releases after every window. */
    private final List<HeldSend> releasing = new ArrayList<>();
    /** True while sends are held: see {@link #holdSends()}. */
    private boolean holding;
    /** While a release shares out its queueing: how; else null, and deliveries are queued as drawn. */
    private Spread spread;
    /** The clocks with deliveries drawn in this release and not queued yet, in the order first drawn. */
    private final List<Deliveries> deferring = new ArrayList<>();
    /** How many deliveries {@link #deferring} holds. */
    private int deferredCount;
    /**
     * A release shares out its queueing from this many deliveries on: fewer are queued in less
     * time (some 100 ns each, a cache miss on the recipient's queue) than waking a thread takes.
     */
    private static final int SPREAD_FROM_DELIVERIES = 1_024;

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
        return endpoint(id, clock);
    }

    /**
     * Joins participant {@code id} as {@link #endpoint(int)} does, with the datagrams sent to it
     * delivered as events of {@code deliveries} and what it sends timed by that clock (the
     * simulator's per-robot queue).
     */
    public Transport endpoint(int id, Clock deliveries) {
        Objects.requireNonNull(deliveries, "deliveries");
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
            heldSince = Arrays.copyOf(heldSince, endpoints.length);
        }
        if (existing != null) {
            replaced.add(existing);
        }
        Endpoint endpoint = new Endpoint(id, deliveries,
                deliveriesByClock.computeIfAbsent(deliveries, Deliveries::new));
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

    /**
     * Datagrams sent so far, per recipient: {@code stats().sent()}, without visiting every
     * endpoint for the others (the simulator's progress asks after every slice of a run).
     */
    public long sent() {
        return sent;
    }

    /** The radio's counters so far. */
    public NetworkStats stats() {
        long[] arrivals = new long[2];
        forEachEndpoint(endpoint -> {
            arrivals[0] += endpoint.received;
            arrivals[1] += endpoint.droppedOnArrival;
        });
        return new NetworkStats(sent, arrivals[0], lost, cut, droppedAtSend + arrivals[1], duplicated);
    }

    /** Datagrams sent and not yet due. */
    public long inFlight() {
        long[] arrived = new long[1];
        forEachEndpoint(endpoint -> arrived[0] += endpoint.arrived);
        return scheduled - arrived[0];
    }

    /**
     * Frames of {@code kind} sent and not yet due, by a frame's kind byte (docs/wire-format.md):
     * the simulator's stop rule waits for shared-memory updates in flight.
     */
    public long inFlight(MessageKind kind) {
        int ordinal = kind.ordinal();
        long[] arrived = new long[1];
        forEachEndpoint(endpoint -> arrived[0] += endpoint.arrivedByKind[ordinal]);
        return scheduledByKind[ordinal] - arrived[0];
    }

    /**
     * From now on, until {@link #releaseHeldSends()}, every endpoint holds what it sends instead
     * of transmitting it: see the class comment. Call it when no endpoint is in use.
     */
    public void holdSends() {
        holding = true;
    }

    /**
     * Transmits every send held since {@link #holdSends()} or the last release, in the order of
     * send time, sender id and the sender's own order, and keeps holding. Call it when no
     * endpoint is in use.
     */
    public void releaseHeldSends() {
        releaseHeldSends(null);
    }

    /**
     * How a release may share out the queueing of its deliveries: {@code task} run once for every
     * index from 0 to {@code count - 1}, on whatever threads, returning when all have run. Each
     * index is the deliveries of one clock, which no other index touches.
     */
    @FunctionalInterface
    public interface Spread {
        void forEach(int count, java.util.function.IntConsumer task);
    }

    /**
     * {@link #releaseHeldSends()}, with the deliveries' queueing on each recipient's clock shared
     * out by {@code spread} (null: done here, as they are drawn). Every draw, and so every
     * delivery and its place in its clock's order, is the same either way: the fates are drawn
     * here, in the order of the sends, and each clock's deliveries are queued in that order, by
     * one thread. The simulator's robots each have a clock of their own, so at a thousand
     * robots the queueing, some 15 % of a patrol's samples, runs side by side with the rest.
     * Call it when no endpoint and no clock of theirs is in use.
     */
    public void releaseHeldSends(Spread spread) {
        this.spread = spread;
        try {
            transmitHeld();
        } finally {
            this.spread = null;
        }
        List<Deliveries> clocks = deferring;
        if (deferredCount >= SPREAD_FROM_DELIVERIES) {
            spread.forEach(clocks.size(), k -> clocks.get(k).awaitDeferred());
        } else {
            for (int k = 0; k < clocks.size(); k++) {
                clocks.get(k).awaitDeferred();
            }
        }
        clocks.clear();
        deferredCount = 0;
    }

    private void transmitHeld() {
        List<HeldSend> sends = releasing;
        int senders = 0;
        for (int id = 0; id < idLimit; id++) {
            if (heldSince[id]) {
                heldSince[id] = false;
                senders += takeHeld(endpoints[id], sends);
            }
        }
        for (Endpoint endpoint : replaced) {
            senders += takeHeld(endpoint, sends);
        }
        // One sender's sends are in its own order, which is also that of its clock's time: sorted already.
        if (senders > 1) {
            sends.sort(HeldSend.ORDER);
        }
        for (HeldSend send : sends) {
            if (send.toId() == HeldSend.BROADCAST) {
                fanOut(send.from(), send.datagram(), send.sentAtMicros());
            } else {
                unicast(send.from(), send.toId(), send.datagram(), send.sentAtMicros());
            }
        }
        sends.clear();
    }

    /**
     * Moves what {@code endpoint} (or null) holds to {@code sends}, and counts its unicasts that
     * were out of reach as dropped; 1 if it held any, else 0.
     */
    private int takeHeld(Endpoint endpoint, List<HeldSend> sends) {
        if (endpoint == null) {
            return 0;
        }
        if (endpoint.unreachedSinceRelease > 0) {
            // As unicast() counts one out of reach: whatever their order, counters only add up.
            endpoint.sent += endpoint.unreachedSinceRelease;
            sent += endpoint.unreachedSinceRelease;
            droppedAtSend += endpoint.unreachedSinceRelease;
            endpoint.unreachedSinceRelease = 0;
        }
        if (endpoint.held.isEmpty()) {
            return 0;
        }
        // One by one: addAll would copy the list into a new array first, for every sender of every window.
        List<HeldSend> held = endpoint.held;
        for (int i = 0; i < held.size(); i++) {
            sends.add(held.get(i));
        }
        held.clear();
        return 1;
    }

    /** A send noted while sends are held: {@code toId} a participant, or {@link #BROADCAST}. */
    private record HeldSend(Endpoint from, int toId, byte[] datagram, long sentAtMicros, long order) {
        static final int BROADCAST = -1;
        /** By send time, sender id, the sender's own order; written out, as it runs after every window. */
        static final Comparator<HeldSend> ORDER = (a, b) -> {
            int byTime = Long.compare(a.sentAtMicros, b.sentAtMicros);
            if (byTime != 0) {
                return byTime;
            }
            int bySender = Integer.compare(a.from.id, b.from.id);
            return bySender != 0 ? bySender : Long.compare(a.order, b.order);
        };
    }

    /**
     * Visits every endpoint that ever joined: those in use by id, then those replaced. No list of
     * them is built: the simulator releases held sends after every window of a run of thousands.
     */
    private void forEachEndpoint(Consumer<Endpoint> visitor) {
        for (int id = 0; id < idLimit; id++) {
            if (endpoints[id] != null) {
                visitor.accept(endpoints[id]);
            }
        }
        replaced.forEach(visitor);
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
        // What the sender alone decides is decided as it sends, held or not.
        if (from.closed || toId < 0 || toId == from.id || datagram.length > FrameCodec.MAX_DATAGRAM_BYTES) {
            from.dropped++;
            return;
        }
        if (holding) {
            if (reach != null && endpointOrNull(toId) != null && !reach.reaches(from.id, toId)) {
                // Dropped at the release without a draw, so counted there (see RadioReach) and not held:
                // at 10,000 robots with a 10 m range almost every anti-entropy summary goes out of reach.
                from.unreachedSinceRelease++;
            } else {
                from.held.add(new HeldSend(from, toId, datagram.clone(), from.clock.nowMicros(), from.held.size()));
            }
            heldSince[from.id] = true;
            return;
        }
        unicast(from, toId, datagram.clone(), from.clock.nowMicros());
    }

    private void unicast(Endpoint from, int toId, byte[] datagram, long sentAtMicros) {
        Endpoint to = endpointOrNull(toId);
        if (to == null) {
            from.dropped++;
            return;
        }
        if (reach != null && !reach.reaches(from.id, toId)) {
            from.sent++;
            sent++;
            droppedAtSend++;
            return;
        }
        transmit(from, to, datagram, sentAtMicros);
    }

    private void broadcast(Endpoint from, byte[] datagram) {
        if (from.closed || datagram.length > FrameCodec.MAX_DATAGRAM_BYTES) {
            from.dropped++;
            return;
        }
        if (holding) {
            from.held.add(new HeldSend(from, HeldSend.BROADCAST, datagram.clone(), from.clock.nowMicros(),
                    from.held.size()));
            heldSince[from.id] = true;
            return;
        }
        fanOut(from, datagram.clone(), from.clock.nowMicros());
    }

    /** One copy of a broadcast to every participant in reach: the cost is the recipients', not the team's. */
    private void fanOut(Endpoint from, byte[] copy, long sentAtMicros) {
        if (reach == null) {
            for (int toId = 0; toId < idLimit; toId++) {
                Endpoint to = endpoints[toId];
                if (to != null && toId != from.id) {
                    transmit(from, to, copy, sentAtMicros);
                }
            }
        } else {
            reach.forEachReached(from.id, toId -> {
                Endpoint to = endpointOrNull(toId);
                if (to != null && toId != from.id) {
                    transmit(from, to, copy, sentAtMicros);
                }
            });
        }
    }

    /** One recipient's fate. The draws, and their order, are the contract of the class comment. */
    private void transmit(Endpoint from, Endpoint to, byte[] datagram, long sentAtMicros) {
        from.sent++;
        sent++;
        if (to.closed || to.radioOff) {
            to.dropped++;
            droppedAtSend++;
            return;
        }
        if (from.radioOff) {
            droppedAtSend++;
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
        scheduleDelivery(to, datagram, now, sentAtMicros);
        if (now.duplicateProbability() > 0 && random.chance(now.duplicateProbability())) {
            duplicated++;
            scheduleDelivery(to, datagram, now, sentAtMicros);
        }
    }

    /**
     * The shortest delay any datagram sent under the conditions in force can have, after rounding
     * to the tick: the simulator runs robots apart for no longer than this.
     */
    public long shortestDelayMicros() {
        long ticks = Math.round((conditions.delayMs() - conditions.jitterMs()) * 1000 / DELIVERY_TICK_MICROS);
        return Math.max(0, ticks) * DELIVERY_TICK_MICROS;
    }

    private void scheduleDelivery(Endpoint to, byte[] datagram, NetworkConditions now, long sentAtMicros) {
        double delayMs = now.delayMs() + (now.jitterMs() > 0 ? random.nextDouble(-now.jitterMs(), now.jitterMs()) : 0);
        int code = datagram.length > 3 ? datagram[3] & 0xFF : NO_KIND;
        MessageKind kind = code == NO_KIND ? null : MessageKind.fromCode(code);
        int ordinal = kind == null ? NO_KIND : kind.ordinal();
        scheduled++;
        if (ordinal != NO_KIND) {
            scheduledByKind[ordinal]++;
        }
        long due = sentAtMicros + Math.round(delayMs * 1000 / DELIVERY_TICK_MICROS) * DELIVERY_TICK_MICROS;
        Delivery delivery = new Delivery(to.id, datagram, ordinal, due);
        if (spread == null) {
            to.deliveries.await(delivery);
        } else {
            deferredCount++;
            if (to.deliveries.defer(delivery)) {
                deferring.add(to.deliveries);
            }
        }
    }

    /**
     * A datagram on its way to participant {@code toId}, due at {@code dueMicros}; {@code kindOrdinal}
     * its frame's {@link MessageKind} ordinal, or {@link #NO_KIND}. Linked to the next one due at
     * the same tick to the same clock.
     */
    private static final class Delivery {
        final int toId;
        final byte[] datagram;
        final int kindOrdinal;
        final long dueMicros;
        Delivery next;

        Delivery(int toId, byte[] datagram, int kindOrdinal, long dueMicros) {
            this.toId = toId;
            this.datagram = datagram;
            this.kindOrdinal = kindOrdinal;
            this.dueMicros = dueMicros;
        }
    }

    /**
     * The deliveries due at one tick to the endpoints of one clock, chained in the order sent,
     * and the clock's event that delivers them. One object for both: at a thousand robots most
     * ticks of a robot's clock bring it one datagram, which came with a queue and an event of
     * its own (an {@code ArrayDeque} with its array, a lambda).
     */
    private static final class DueBucket implements Runnable {
        private final Deliveries owner;
        final long dueMicros;
        Delivery first;
        private Delivery last;

        DueBucket(Deliveries owner, long dueMicros) {
            this.owner = owner;
            this.dueMicros = dueMicros;
        }

        void append(Delivery delivery) {
            if (first == null) {
                first = delivery;
            } else {
                last.next = delivery;
            }
            last = delivery;
        }

        @Override
        public void run() {
            owner.deliverDue(this);
        }
    }

    /**
     * The deliveries due to the endpoints of one clock, by due time: one event of the clock
     * delivers everything due at a tick, in the order it was sent, so a broadcast to a thousand
     * robots on one clock is tens of events, not a thousand. It is touched where deliveries are
     * scheduled and where they come due, which the simulator never does at once.
     */
    private final class Deliveries {
        private final Clock clock;
        private final DueTable<DueBucket> dueAt = new DueTable<>();
        /** Drawn in a release that shares out its queueing, in the order drawn; queued by {@link #awaitDeferred}. */
        private final List<Delivery> deferred = new ArrayList<>();

        Deliveries(Clock clock) {
            this.clock = clock;
        }

        void await(Delivery delivery) {
            long due = delivery.dueMicros;
            DueBucket bucket = dueAt.get(due);
            if (bucket == null) {
                bucket = new DueBucket(this, due);
                dueAt.put(due, bucket);
                clock.schedule(due - clock.nowMicros(), bucket);
            }
            bucket.append(delivery);
        }

        /** Notes a delivery to queue later, in this order; true if it is the first since the last {@link #awaitDeferred}. */
        boolean defer(Delivery delivery) {
            deferred.add(delivery);
            return deferred.size() == 1;
        }

        /** Queues the deliveries noted, in the order noted. */
        void awaitDeferred() {
            for (int i = 0; i < deferred.size(); i++) {
                await(deferred.get(i));
            }
            deferred.clear();
        }

        private void deliverDue(DueBucket bucket) {
            // Out of the table first: a datagram sent now and due at once goes to a new bucket, as it did.
            dueAt.remove(bucket.dueMicros);
            for (Delivery delivery = bucket.first; delivery != null; delivery = delivery.next) {
                // Looked up on arrival: a robot that restarted in the meantime receives it, as on a real network.
                Endpoint target = endpoints[delivery.toId];
                target.arrived++;
                if (delivery.kindOrdinal != NO_KIND) {
                    target.arrivedByKind[delivery.kindOrdinal]++;
                }
                Consumer<byte[]> receiver = target.receiver;
                if (target.closed || target.radioOff || receiver == null) {
                    target.dropped++;
                    target.droppedOnArrival++;
                    continue;
                }
                target.received++;
                receiver.accept(delivery.datagram);
            }
        }
    }

    private final class Endpoint implements Transport {
        final int id;
        /** The clock its sends are timed by. */
        final Clock clock;
        /** The queue of deliveries to it: that of its clock. */
        final Deliveries deliveries;
        Consumer<byte[]> receiver;
        boolean closed;
        /** Switched off with {@link #setRadio}; unlike {@code closed}, it can come back on. */
        boolean radioOff;
        // Plain counters: an endpoint lives on its clock's thread.
        long sent;
        long received;
        long dropped;
        /** Dropped as they arrived: closed, off, or no receiver. */
        long droppedOnArrival;
        /** Deliveries that came due, delivered or dropped. */
        long arrived;
        final long[] arrivedByKind = new long[KIND_COUNT];
        /** Sends noted while sends are held. */
        final List<HeldSend> held = new ArrayList<>();
        /** Unicasts sent while sends are held to a participant out of reach: counted at the release. */
        long unreachedSinceRelease;

        Endpoint(int id, Clock clock, Deliveries deliveries) {
            this.id = id;
            this.clock = clock;
            this.deliveries = deliveries;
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
