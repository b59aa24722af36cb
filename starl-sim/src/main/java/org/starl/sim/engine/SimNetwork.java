package org.starl.sim.engine;

import java.util.ArrayDeque;
import java.util.HashMap;
import java.util.List;
import java.util.function.Consumer;
import org.starl.runtime.net.MessageKind;
import org.starl.runtime.net.Transport;
import org.starl.runtime.net.TransportStats;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.ManualClock;
import org.starl.sim.scenario.Scenario;

/**
 * The radio of a simulation: every datagram a robot sends is, per recipient, lost with the
 * scenario's probability, cut by a partition, out of range, or delivered after
 * {@code delay ± jitter} (uniform; which reorders), sometimes twice. Deliveries are events on
 * the one clock; a crashed robot neither sends nor receives.
 */
final class SimNetwork {
    /** Delivery times are multiples of this: 0.1 ms, small beside any delay a scenario sets. */
    static final long DELIVERY_TICK_MICROS = 100;
    private final ManualClock queue;
    private final RandomSource random;
    private final Scenario.NetworkSpec spec;
    private final Endpoint[] endpoints;
    /** Deliveries waiting, by due time: see {@link #scheduleDelivery}. */
    private final HashMap<Long, ArrayDeque<Delivery>> dueAt = new HashMap<>();
    private final World world;
    private int[] partitionGroup;

    private long sent;
    private long delivered;
    private long lost;
    private long inFlight;
    private long updatesInFlight;

    SimNetwork(ManualClock queue, RandomSource random, Scenario.NetworkSpec spec, int robots, World world) {
        this.queue = queue;
        this.random = random;
        this.spec = spec;
        this.world = world;
        this.endpoints = new Endpoint[robots];
        for (int id = 0; id < robots; id++) {
            endpoints[id] = new Endpoint(id);
        }
    }

    Transport endpoint(int id) {
        return endpoints[id];
    }

    /** Messages between robots of different {@code groups} are dropped until {@link #heal()}. */
    void partition(List<List<Integer>> groups) {
        partitionGroup = new int[endpoints.length];
        java.util.Arrays.fill(partitionGroup, -1);
        for (int g = 0; g < groups.size(); g++) {
            for (int id : groups.get(g)) {
                partitionGroup[id] = g;
            }
        }
    }

    void heal() {
        partitionGroup = null;
    }

    /** The robot's radio is off for good. */
    void silence(int id) {
        endpoints[id].silenced = true;
    }

    /** Turns robot {@code id}'s radio on or off: while off, what it sends and what is sent to it is lost. */
    void radio(int id, boolean on) {
        endpoints[id].radioOff = !on;
    }

    boolean radioOn(int id) {
        return !endpoints[id].radioOff && !endpoints[id].silenced;
    }

    long sent() {
        return sent;
    }

    long delivered() {
        return delivered;
    }

    long lost() {
        return lost;
    }

    long inFlight() {
        return inFlight;
    }

    /** Shared-memory updates not yet delivered (anti-entropy digests, always flowing, are not counted). */
    long updatesInFlight() {
        return updatesInFlight;
    }

    private static boolean isUpdate(byte[] datagram) {
        // Byte 3 of a frame is its message kind (docs/wire-format.md).
        return datagram.length > 3 && datagram[3] == MessageKind.DSM_UPDATE.code();
    }

    private boolean cut(int from, int to) {
        int[] groups = partitionGroup;
        // A robot in no group of a partition is cut off from every group.
        return groups != null && (groups[from] != groups[to] || groups[from] < 0);
    }

    private void transmit(int from, int to, byte[] datagram) {
        sent++;
        Endpoint target = endpoints[to];
        if (target.silenced || target.radioOff || endpoints[from].radioOff || cut(from, to)
                || random.chance(spec.loss())) {
            lost++;
            return;
        }
        scheduleDelivery(target, datagram);
        if (spec.duplicate() > 0 && random.chance(spec.duplicate())) {
            scheduleDelivery(target, datagram);
        }
    }

    private void scheduleDelivery(Endpoint target, byte[] datagram) {
        double delayMs = spec.delayMs() + (spec.jitterMs() > 0 ? random.nextDouble(-spec.jitterMs(), spec.jitterMs()) : 0);
        inFlight++;
        boolean update = isUpdate(datagram);
        if (update) {
            updatesInFlight++;
        }
        // Delivery times are rounded to a tick, and one event delivers everything due at a tick,
        // in the order it was sent: a broadcast to a thousand robots is tens of events, not a
        // thousand, and the event queue stays small.
        long due = queue.nowMicros() + Math.round(delayMs * 1000 / DELIVERY_TICK_MICROS) * DELIVERY_TICK_MICROS;
        ArrayDeque<Delivery> bucket = dueAt.get(due);
        if (bucket == null) {
            bucket = new ArrayDeque<>();
            dueAt.put(due, bucket);
            queue.schedule(due - queue.nowMicros(), () -> deliverDue(due));
        }
        bucket.add(new Delivery(target, datagram, update));
    }

    private record Delivery(Endpoint target, byte[] datagram, boolean update) {
    }

    private void deliverDue(long due) {
        ArrayDeque<Delivery> bucket = dueAt.remove(due);
        for (Delivery delivery : bucket) {
            inFlight--;
            if (delivery.update()) {
                updatesInFlight--;
            }
            if (delivery.target().silenced || delivery.target().radioOff) {
                lost++;
                continue;
            }
            delivered++;
            delivery.target().receiver.accept(delivery.datagram());
        }
    }

    private final class Endpoint implements Transport {
        final int id;
        Consumer<byte[]> receiver = bytes -> { };
        boolean silenced;
        /** Switched off by a viewer; unlike {@code silenced}, it can come back on. */
        boolean radioOff;
        long sentHere;

        Endpoint(int id) {
            this.id = id;
        }

        @Override
        public int selfId() {
            return id;
        }

        @Override
        public void send(int peerId, byte[] datagram) {
            if (silenced || peerId < 0 || peerId >= endpoints.length || peerId == id) {
                return;
            }
            sentHere++;
            if (spec.rangeMm() != null && !world.withinRange(id, peerId, spec.rangeMm())) {
                sent++;
                lost++;
                return;
            }
            transmit(id, peerId, datagram);
        }

        @Override
        public void broadcast(byte[] datagram) {
            if (silenced) {
                return;
            }
            sentHere++;
            if (spec.rangeMm() == null) {
                for (int to = 0; to < endpoints.length; to++) {
                    if (to != id) {
                        transmit(id, to, datagram);
                    }
                }
            } else {
                world.forEachInRange(id, spec.rangeMm(), to -> transmit(id, to, datagram));
            }
        }

        @Override
        public void setReceiver(Consumer<byte[]> newReceiver) {
            receiver = newReceiver;
        }

        @Override
        public TransportStats stats() {
            return new TransportStats(sentHere, 0, 0);
        }

        @Override
        public void close() {
            silenced = true;
        }
    }
}
