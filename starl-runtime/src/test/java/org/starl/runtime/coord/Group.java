package org.starl.runtime.coord;

import java.util.ArrayList;
import java.util.List;
import org.starl.runtime.dsm.DsmConfig;
import org.starl.runtime.dsm.MwVariable;
import org.starl.runtime.dsm.SharedMemory;
import org.starl.runtime.dsm.ValueType;
import org.starl.runtime.net.FrameCodec;
import org.starl.runtime.net.GroupKey;
import org.starl.runtime.net.Messenger;
import org.starl.runtime.net.NetworkConditions;
import org.starl.runtime.net.SimulatedRadio;
import org.starl.runtime.net.Transport;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.ManualClock;
import org.starl.runtime.trace.TraceSink;

/** A group of robots with shared memory and coordination services over one lossy simulated radio. */
final class Group {
    static final NetworkConditions LOSSY = new NetworkConditions(10, 5, 0.30, 0.10);
    private static final GroupKey KEY = GroupKey.fromPassphrase("coord-test");

    final ManualClock clock = new ManualClock();
    final SimulatedRadio network;
    final List<Coordination> robots = new ArrayList<>();
    final List<SharedMemory> memories = new ArrayList<>();
    final List<MwVariable<Long>> counters = new ArrayList<>();
    final List<Messenger> messengers = new ArrayList<>();
    private final List<Transport> transports = new ArrayList<>();
    final boolean[] crashed;

    Group(int size, long seed, NetworkConditions conditions, CoordConfig config) {
        network = new SimulatedRadio(clock, RandomSource.seeded(seed));
        network.setConditions(conditions);
        RandomSource seeds = RandomSource.seeded(seed + 1);
        crashed = new boolean[size];
        for (int id = 0; id < size; id++) {
            Transport transport = network.endpoint(id);
            Messenger messenger = new Messenger(transport, new FrameCodec(1, KEY, id), 0);
            SharedMemory memory = new SharedMemory(messenger, size, clock, seeds.split(), TraceSink.NONE,
                    DsmConfig.DEFAULT);
            counters.add(memory.multiWriter("counter", ValueType.INT, 0L));
            transports.add(transport);
            messengers.add(messenger);
            memories.add(memory);
            robots.add(new Coordination(messenger, size, clock, memory, config));
        }
    }

    Group(int size, long seed) {
        this(size, seed, LOSSY, CoordConfig.DEFAULT);
    }

    void start() {
        for (int id = 0; id < robots.size(); id++) {
            memories.get(id).start();
            robots.get(id).start();
        }
    }

    /** Crash fault: the robot stops sending and receiving, at once and for good. */
    void crash(int id) {
        crashed[id] = true;
        robots.get(id).stop();
        memories.get(id).stop();
        transports.get(id).close();
    }

    int size() {
        return robots.size();
    }

    /** The leader every live robot names, or -2 if they disagree. */
    int agreedLeader() {
        int agreed = -3;
        for (int id = 0; id < size(); id++) {
            if (crashed[id]) {
                continue;
            }
            int leader = robots.get(id).election().leader();
            if (agreed == -3) {
                agreed = leader;
            } else if (agreed != leader) {
                return -2;
            }
        }
        return agreed;
    }

    int lowestLive() {
        for (int id = 0; id < size(); id++) {
            if (!crashed[id]) {
                return id;
            }
        }
        return -1;
    }

    /** Advances in steps of {@code stepMicros} until {@code done} holds or {@code limitMicros} pass; the time taken, or -1. */
    long runUntil(java.util.function.BooleanSupplier done, long stepMicros, long limitMicros) {
        long start = clock.nowMicros();
        while (clock.nowMicros() - start <= limitMicros) {
            if (done.getAsBoolean()) {
                return clock.nowMicros() - start;
            }
            clock.advanceBy(stepMicros);
        }
        return -1;
    }

    long messagesSent() {
        long total = 0;
        for (Messenger messenger : messengers) {
            total += messenger.stats().sent();
        }
        return total;
    }
}
