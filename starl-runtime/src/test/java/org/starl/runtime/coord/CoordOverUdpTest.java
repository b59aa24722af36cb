package org.starl.runtime.coord;

import static org.assertj.core.api.Assertions.assertThat;

import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import java.util.function.Supplier;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.starl.runtime.dsm.DsmConfig;
import org.starl.runtime.dsm.MwVariable;
import org.starl.runtime.dsm.SharedMemory;
import org.starl.runtime.dsm.ValueType;
import org.starl.runtime.net.FrameCodec;
import org.starl.runtime.net.GroupKey;
import org.starl.runtime.net.Messenger;
import org.starl.runtime.net.UdpConfig;
import org.starl.runtime.net.UdpTransport;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.WallClock;
import org.starl.runtime.trace.TraceSink;

/** Election, atomic increments and consensus between robots on 127.0.0.1 over real UDP, each on its own clock thread. */
@Timeout(60)
class CoordOverUdpTest {
    private static final int ROBOTS = 3;
    private static final int ROUNDS = 3;
    private static final GroupKey KEY = GroupKey.fromPassphrase("udp coord test");
    private static final long WAIT_MS = 20_000;
    private static final CoordConfig FAST = new CoordConfig(20_000, 200_000, 20_000, 400_000);

    private final List<AutoCloseable> resources = new ArrayList<>();
    private final WallClock timer = new WallClock("coord-udp-timer", e -> { });

    private final class Robot {
        final WallClock clock;
        final UdpTransport transport;
        SharedMemory memory;
        Coordination coordination;
        MwVariable<Long> counter;
        int done;

        Robot(int id) throws Exception {
            clock = new WallClock("coord-udp-robot-" + id, e -> { });
            resources.add(clock);
            transport = UdpTransport.open(UdpConfig.unicast(id, new InetSocketAddress(InetAddress.getLoopbackAddress(), 0),
                    Map.of()), clock);
            resources.add(transport);
            on(() -> {
                Messenger messenger = new Messenger(transport, new FrameCodec(4, KEY, id), 0);
                memory = new SharedMemory(messenger, ROBOTS, clock, RandomSource.seeded(id), TraceSink.NONE,
                        new DsmConfig(50_000, 1364, 0));
                counter = memory.multiWriter("counter", ValueType.INT, 0L);
                coordination = new Coordination(messenger, ROBOTS, clock, memory, FAST);
                return null;
            });
        }

        void start() throws Exception {
            on(() -> {
                memory.start();
                coordination.start();
                clock.schedulePeriodic(0, 10_000, this::step);
                coordination.consensus().propose(1, 40 + coordination.detector().selfId());
                return null;
            });
        }

        /** What an atomic block does: increment under the lock, ROUNDS times. */
        private void step() {
            if (done >= ROUNDS) {
                return;
            }
            LockService locks = coordination.locks();
            if (!locks.holds("inc")) {
                locks.request("inc");
                return;
            }
            counter.set(counter.get() + 1);
            locks.release("inc", memory.publishPending());
            done++;
        }

        <T> T on(Supplier<T> work) throws Exception {
            CompletableFuture<T> result = new CompletableFuture<>();
            clock.execute(() -> result.complete(work.get()));
            return result.get(WAIT_MS, TimeUnit.MILLISECONDS);
        }

        <T> T read(Supplier<T> reading) {
            try {
                return on(reading);
            } catch (Exception e) {
                throw new AssertionError(e);
            }
        }
    }

    @AfterEach
    void close() throws Exception {
        for (int i = resources.size() - 1; i >= 0; i--) {
            resources.get(i).close();
        }
        timer.close();
    }

    private boolean eventually(Supplier<Boolean> condition) {
        long deadline = timer.nowMicros() + WAIT_MS * 1000;
        while (timer.nowMicros() < deadline) {
            if (condition.get()) {
                return true;
            }
            CompletableFuture<Void> tick = new CompletableFuture<>();
            timer.schedule(10_000, () -> tick.complete(null));
            tick.join();
        }
        return condition.get();
    }

    @Test
    void robotsElectAgreeAndIncrementUnderTheLockOverUdp() throws Exception {
        List<Robot> robots = new ArrayList<>();
        Map<Integer, InetSocketAddress> addresses = new TreeMap<>();
        for (int id = 0; id < ROBOTS; id++) {
            Robot robot = new Robot(id);
            robots.add(robot);
            addresses.put(id, robot.transport.localAddress());
        }
        for (Robot robot : robots) {
            robot.transport.setParticipants(addresses);
        }
        for (Robot robot : robots) {
            robot.start();
        }
        assertThat(eventually(() -> robots.stream().allMatch(
                robot -> robot.read(() -> robot.coordination.election().leader()) == 0))).isTrue();
        assertThat(eventually(() -> robots.stream().allMatch(
                robot -> robot.read(() -> robot.counter.get()) == ROBOTS * ROUNDS))).isTrue();
        assertThat(eventually(() -> robots.stream().allMatch(
                robot -> robot.read(() -> robot.coordination.consensus().decided(1))))).isTrue();
        long decision = robots.get(0).read(() -> robots.get(0).coordination.consensus().decision(1));
        assertThat(decision).isBetween(40L, 42L);
        for (Robot robot : robots) {
            assertThat(robot.read(() -> robot.coordination.consensus().decision(1))).isEqualTo(decision);
        }
    }
}
