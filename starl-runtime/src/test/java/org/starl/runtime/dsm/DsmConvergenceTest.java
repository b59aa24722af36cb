package org.starl.runtime.dsm;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.net.FrameCodec;
import org.starl.runtime.net.GroupKey;
import org.starl.runtime.net.Messenger;
import org.starl.runtime.net.NetworkConditions;
import org.starl.runtime.net.SimulatedRadio;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.ManualClock;
import org.starl.runtime.trace.TraceSink;

/**
 * The whole stack — shared memory, messenger with its codec, in-memory network — under heavy
 * faults: 8 replicas, 30% loss, 10% duplication, jitter that reorders, random writers.
 */
class DsmConvergenceTest {
    private static final int ROBOTS = 8;
    private static final int GROUP = 3;
    private static final GroupKey KEY = GroupKey.fromPassphrase("convergence");
    private static final NetworkConditions FAULTY = new NetworkConditions(20, 15, 0.30, 0.10);
    private static final NetworkConditions HEALTHY = new NetworkConditions(20, 15, 0, 0);
    private static final long WRITE_EVERY_MICROS = 37_000;
    private static final long FAULTY_FOR_MICROS = 20_000_000;
    private static final long CONVERGE_WITHIN_MICROS = 2_000_000;

    private final ManualClock clock = new ManualClock();
    private final SimulatedRadio network = new SimulatedRadio(clock, RandomSource.seeded(77));
    private final List<SharedMemory> replicas = new ArrayList<>();
    private final List<SwVariable<ItemPosition>> positions = new ArrayList<>();
    private final List<MwVariable<Long>> counters = new ArrayList<>();
    private final List<MwVariable<String>> labels = new ArrayList<>();

    /** The last write of each slot: what every replica must hold in the end. */
    private final Map<String, Object> expected = new HashMap<>();
    private final Map<String, Stamp> expectedStamp = new HashMap<>();

    DsmConvergenceTest() {
        RandomSource seeds = RandomSource.seeded(78);
        for (int id = 0; id < ROBOTS; id++) {
            Messenger messenger = new Messenger(network.endpoint(id), new FrameCodec(GROUP, KEY, id), 0);
            SharedMemory memory = new SharedMemory(messenger, ROBOTS, clock, seeds.split(), TraceSink.NONE,
                    DsmConfig.DEFAULT);
            positions.add(memory.singleWriter("pos", ValueType.POSITION, ItemPosition.ORIGIN));
            counters.add(memory.multiWriter("counter", ValueType.INT, 0L));
            labels.add(memory.multiWriter("label", ValueType.STRING, ""));
            replicas.add(memory);
        }
    }

    private void write(RandomSource random) {
        int robot = random.nextInt(ROBOTS);
        SharedMemory memory = replicas.get(robot);
        switch (random.nextInt(3)) {
            case 0 -> {
                ItemPosition p = ItemPosition.of(random.nextInt(5000), random.nextInt(3000));
                positions.get(robot).set(robot, p);
                note("pos[" + robot + "]", p, memory.stampOf("pos", robot));
            }
            case 1 -> {
                long value = counters.get(robot).get() + 1;
                counters.get(robot).set(value);
                note("counter", value, memory.stampOf("counter", -1));
            }
            default -> {
                String label = "robot " + robot + " at " + clock.nowMicros();
                labels.get(robot).set(label);
                note("label", label, memory.stampOf("label", -1));
            }
        }
        memory.publishPending();
    }

    private void note(String slot, Object value, Stamp stamp) {
        Stamp previous = expectedStamp.get(slot);
        if (previous == null || stamp.isNewerThan(previous)) {
            expected.put(slot, value);
            expectedStamp.put(slot, stamp);
        }
    }

    private boolean allAgreeOnTheLastWrites() {
        for (SharedMemory replica : replicas) {
            Map<String, Object> view = replica.view();
            for (Map.Entry<String, Object> slot : expected.entrySet()) {
                if (!slot.getValue().equals(view.get(slot.getKey()))) {
                    return false;
                }
            }
            if (!view.equals(replicas.get(0).view())) {
                return false;
            }
        }
        return true;
    }

    @Test
    void afterTheFaultsStopEveryReplicaHoldsEveryLastWriteWithinTwoSeconds() {
        network.setConditions(FAULTY);
        replicas.forEach(SharedMemory::start);
        RandomSource writers = RandomSource.seeded(79);
        clock.schedulePeriodic(0, WRITE_EVERY_MICROS, () -> {
            if (clock.nowMicros() < FAULTY_FOR_MICROS) {
                write(writers);
            }
        });
        clock.advanceTo(FAULTY_FOR_MICROS);
        assertThat(allAgreeOnTheLastWrites()).as("the faults kept the replicas apart").isFalse();
        assertThat(network.stats().lost()).isPositive();
        assertThat(network.stats().duplicated()).isPositive();

        network.setConditions(HEALTHY);
        long healedAt = clock.nowMicros();
        while (!allAgreeOnTheLastWrites() && clock.nowMicros() - healedAt <= CONVERGE_WITHIN_MICROS) {
            clock.advanceBy(10_000);
        }
        assertThat(allAgreeOnTheLastWrites()).as("converged within 2 s of virtual time").isTrue();
        assertThat(expected).hasSize(ROBOTS + 2);
        // A robot's own writes never go backwards, whatever arrived: each holds its last write.
        for (int robot = 0; robot < ROBOTS; robot++) {
            assertThat(positions.get(robot).get(robot)).isEqualTo(expected.get("pos[" + robot + "]"));
        }
    }
}
