package org.starl.runtime.dsm;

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
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.net.FrameCodec;
import org.starl.runtime.net.GroupKey;
import org.starl.runtime.net.Messenger;
import org.starl.runtime.net.RejectReason;
import org.starl.runtime.net.UdpConfig;
import org.starl.runtime.net.UdpTransport;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.WallClock;
import org.starl.runtime.trace.TraceSink;

/** Robots on 127.0.0.1 share variables over real UDP sockets, each on its own clock thread. */
@Timeout(30)
class DsmOverUdpTest {
    private static final int ROBOTS = 3;
    private static final int GROUP = 9;
    private static final GroupKey KEY = GroupKey.fromPassphrase("udp dsm test");
    private static final long WAIT_MS = 5_000;

    private final List<AutoCloseable> resources = new ArrayList<>();
    private final WallClock timer = new WallClock("dsm-udp-timer", e -> { });

    /** One robot's stack; its state is touched only on its clock thread. */
    private final class Robot {
        final WallClock clock;
        final UdpTransport transport;
        Messenger messenger;
        SharedMemory memory;
        SwVariable<ItemPosition> pos;
        MwVariable<Long> index;

        Robot(int id, GroupKey key) throws Exception {
            clock = new WallClock("dsm-udp-robot-" + id, e -> { });
            resources.add(clock);
            transport = UdpTransport.open(UdpConfig.unicast(id, new InetSocketAddress(InetAddress.getLoopbackAddress(), 0),
                    Map.of()), clock);
            resources.add(transport);
            on(() -> {
                messenger = new Messenger(transport, new FrameCodec(GROUP, key, id), 0);
                memory = new SharedMemory(messenger, ROBOTS, clock, RandomSource.seeded(id), TraceSink.NONE,
                        new DsmConfig(50_000, 1364, 0));
                pos = memory.singleWriter("pos", ValueType.POSITION, ItemPosition.ORIGIN);
                index = memory.multiWriter("index", ValueType.INT, 0L);
                memory.start();
                return null;
            });
        }

        <T> T on(Supplier<T> work) throws Exception {
            CompletableFuture<T> result = new CompletableFuture<>();
            clock.execute(() -> result.complete(work.get()));
            return result.get(WAIT_MS, TimeUnit.MILLISECONDS);
        }
    }

    @AfterEach
    void close() throws Exception {
        for (int i = resources.size() - 1; i >= 0; i--) {
            resources.get(i).close();
        }
        timer.close();
    }

    private List<Robot> group(GroupKey... keys) throws Exception {
        List<Robot> robots = new ArrayList<>();
        Map<Integer, InetSocketAddress> addresses = new TreeMap<>();
        for (int id = 0; id < keys.length; id++) {
            Robot robot = new Robot(id, keys[id]);
            robots.add(robot);
            addresses.put(id, robot.transport.localAddress());
        }
        for (Robot robot : robots) {
            robot.transport.setParticipants(addresses);
        }
        return robots;
    }

    private boolean eventually(Supplier<Boolean> condition) throws InterruptedException {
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

    private static <T> T read(Robot robot, Supplier<T> reading) {
        try {
            return robot.on(reading);
        } catch (Exception e) {
            throw new AssertionError(e);
        }
    }

    @Test
    void writesOnOneRobotBecomeVisibleOnTheOthers() throws Exception {
        List<Robot> robots = group(KEY, KEY, KEY);
        robots.get(0).on(() -> {
            robots.get(0).pos.set(0, ItemPosition.of(100, 200));
            robots.get(0).memory.publishPending();
            return null;
        });
        robots.get(2).on(() -> {
            robots.get(2).index.set(7L);
            robots.get(2).memory.publishPending();
            return null;
        });
        for (Robot robot : robots) {
            assertThat(eventually(() -> read(robot, () -> robot.pos.get(0).equals(ItemPosition.of(100, 200))
                    && robot.index.get() == 7L))).isTrue();
        }
    }

    @Test
    void aRobotWithTheWrongKeyCannotChangeAnything() throws Exception {
        List<Robot> robots = group(KEY, KEY, GroupKey.fromPassphrase("an intruder"));
        Robot intruder = robots.get(2);
        intruder.on(() -> {
            intruder.pos.set(2, ItemPosition.of(666, 666));
            intruder.index.set(666L);
            intruder.memory.publishPending();
            return null;
        });
        Robot victim = robots.get(0);
        assertThat(eventually(() -> read(victim, () -> victim.messenger.stats().rejected(RejectReason.BAD_TAG) > 0)))
                .isTrue();
        assertThat(read(victim, () -> victim.pos.get(2))).isEqualTo(ItemPosition.ORIGIN);
        assertThat(read(victim, () -> victim.index.get())).isZero();
    }
}
