package org.starl.bench;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.starl.runtime.coord.CoordConfig;
import org.starl.runtime.coord.Coordination;
import org.starl.runtime.coord.LockService;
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

/**
 * The coordination services in virtual time, for 5 and 50 robots over the simulated radio
 * with 10 ms delay, 5 ms jitter and 10% loss, default settings (100 ms heartbeats, 1 s
 * suspicion timeout, 100 ms retries, 2 s leases): time to elect a leader and to re-elect after
 * the leader crashes; lock hand-over time and messages per acquisition while every robot
 * keeps asking; consensus rounds and time to decide with every robot proposing.
 */
public final class CoordinationBenchmark implements Benchmark {
    private static final NetworkConditions NETWORK = new NetworkConditions(10, 5, 0.10, 0);
    private static final long STEP_MICROS = 5_000;
    private static final long LIMIT_MICROS = 600_000_000;
    private static final int ACQUISITIONS_PER_ROBOT = 3;

    @Override
    public String name() {
        return "coord";
    }

    @Override
    public String description() {
        return "coordination services in virtual time: election, re-election, lock hand-over, consensus (5, 50 robots)";
    }

    @Override
    public List<Figure> run() {
        List<Figure> figures = new ArrayList<>();
        for (int robots : new int[] {5, 50}) {
            election(robots, figures);
            locks(robots, figures);
            consensus(robots, figures);
        }
        return figures;
    }

    private static void election(int robots, List<Figure> figures) {
        Group group = new Group(robots, 1);
        group.start();
        long elect = group.runUntil(() -> group.agreedLeader() == 0);
        group.crash(0);
        long reelect = group.runUntil(() -> group.agreedLeader() == 1);
        figures.add(new Figure(label(robots, "time to elect a leader"), seconds(elect), "s"));
        figures.add(new Figure(label(robots, "time to re-elect after the leader crashes"), seconds(reelect), "s"));
    }

    private static void locks(int robots, List<Figure> figures) {
        Group group = new Group(robots, 2);
        group.start();
        group.runUntil(() -> group.agreedLeader() == 0);
        int[] done = new int[robots];
        long[] lastEffect = {-1};
        long[] gaps = {0};
        int[] effects = {0};
        long before = group.lockMessages();
        long start = group.clock.nowMicros();
        group.runUntil(() -> {
            boolean all = true;
            for (int id = 0; id < robots; id++) {
                if (done[id] >= ACQUISITIONS_PER_ROBOT) {
                    continue;
                }
                all = false;
                LockService locks = group.robots.get(id).locks();
                if (!locks.holds("bench")) {
                    locks.request("bench");
                    continue;
                }
                group.counters.get(id).set(group.counters.get(id).get() + 1);
                locks.release("bench", group.memories.get(id).publishPending());
                long now = group.clock.nowMicros();
                if (lastEffect[0] >= 0) {
                    gaps[0] += now - lastEffect[0];
                }
                lastEffect[0] = now;
                effects[0]++;
                done[id]++;
            }
            return all;
        });
        long total = robots * (long) ACQUISITIONS_PER_ROBOT;
        if (effects[0] != total || group.counters.get(0).get() > total) {
            throw new IllegalStateException("lock workload did not complete: " + effects[0] + " of " + total);
        }
        figures.add(new Figure(label(robots, "lock hand-over time (release to next effect)"),
                seconds(gaps[0]) / (effects[0] - 1) * 1000, "ms"));
        figures.add(new Figure(label(robots, "lock datagrams per acquisition"),
                (group.lockMessages() - before) / (double) total, "datagrams"));
        figures.add(new Figure(label(robots, "lock workload, " + total + " acquisitions"),
                seconds(group.clock.nowMicros() - start), "s"));
    }

    private static void consensus(int robots, List<Figure> figures) {
        Group group = new Group(robots, 3);
        group.start();
        group.runUntil(() -> group.agreedLeader() == 0);
        for (int id = 0; id < robots; id++) {
            group.robots.get(id).consensus().propose(1, 1000 + id);
        }
        long took = group.runUntil(() -> {
            for (Coordination robot : group.robots) {
                if (!robot.consensus().decided(1)) {
                    return false;
                }
            }
            return true;
        });
        long value = group.robots.get(0).consensus().decision(1);
        for (Coordination robot : group.robots) {
            if (robot.consensus().decision(1) != value) {
                throw new IllegalStateException("consensus disagreed");
            }
        }
        figures.add(new Figure(label(robots, "consensus rounds (leader's accept broadcasts)"),
                group.robots.get(0).consensus().acceptRounds(), "rounds"));
        figures.add(new Figure(label(robots, "consensus, time until every robot decided"), seconds(took), "s"));
    }

    private static String label(int robots, String what) {
        return String.format(Locale.ROOT, "%d robots: %s", robots, what);
    }

    private static double seconds(long micros) {
        return micros / 1e6;
    }

    /** Robots with shared memory and coordination over one simulated radio. */
    private static final class Group {
        final ManualClock clock = new ManualClock();
        final List<Coordination> robots = new ArrayList<>();
        final List<SharedMemory> memories = new ArrayList<>();
        final List<MwVariable<Long>> counters = new ArrayList<>();
        final List<Transport> transports = new ArrayList<>();
        final boolean[] crashed;

        Group(int size, long seed) {
            SimulatedRadio network = new SimulatedRadio(clock, RandomSource.seeded(seed));
            network.setConditions(NETWORK);
            RandomSource seeds = RandomSource.seeded(seed + 1);
            GroupKey key = GroupKey.fromPassphrase("coord-bench");
            crashed = new boolean[size];
            for (int id = 0; id < size; id++) {
                Transport transport = network.endpoint(id);
                Messenger messenger = new Messenger(transport, new FrameCodec(1, key, id), 0);
                SharedMemory memory = new SharedMemory(messenger, size, clock, seeds.split(), TraceSink.NONE,
                        DsmConfig.DEFAULT);
                counters.add(memory.multiWriter("counter", ValueType.INT, 0L));
                transports.add(transport);
                memories.add(memory);
                robots.add(new Coordination(messenger, size, clock, memory, CoordConfig.DEFAULT));
            }
        }

        void start() {
            for (int id = 0; id < robots.size(); id++) {
                memories.get(id).start();
                robots.get(id).start();
            }
        }

        void crash(int id) {
            crashed[id] = true;
            robots.get(id).stop();
            memories.get(id).stop();
            transports.get(id).close();
        }

        int agreedLeader() {
            int agreed = -3;
            for (int id = 0; id < robots.size(); id++) {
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

        /** Lock datagrams: requests and grants are one each, a release one per peer. */
        long lockMessages() {
            long total = 0;
            for (Coordination robot : robots) {
                LockService locks = robot.locks();
                total += locks.requestsSent() + locks.grantsSent() + locks.releasesSent() * (robots.size() - 1);
            }
            return total;
        }

        long runUntil(java.util.function.BooleanSupplier done) {
            long start = clock.nowMicros();
            while (!done.getAsBoolean()) {
                if (clock.nowMicros() - start > LIMIT_MICROS) {
                    throw new IllegalStateException("no progress within " + LIMIT_MICROS / 1_000_000 + " s");
                }
                clock.advanceBy(STEP_MICROS);
            }
            return clock.nowMicros() - start;
        }
    }
}
