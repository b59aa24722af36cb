package org.starl.runtime.dsm;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.starl.runtime.net.MessageKind;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.ManualClock;
import org.starl.runtime.trace.TraceSink;

/**
 * A replica in a group of 10,000 robots keeps the slots written, not one per robot: what lets
 * the simulator run 10,000 robots in a few hundred MB. Four of the robots have a replica; the
 * others are silent members of the group.
 */
class LargeGroupReplicaTest {
    private static final int GROUP = 10_000;
    private static final int[] IDS = {0, 17, 4242, 9999};

    private final ManualClock clock = new ManualClock();
    private final DirectChannels network = new DirectChannels(clock, GROUP);
    private final List<SharedMemory> replicas = new ArrayList<>();
    private final List<SwVariable<Long>> laps = new ArrayList<>();

    LargeGroupReplicaTest() {
        RandomSource seeds = RandomSource.seeded(3);
        for (int id : IDS) {
            SharedMemory memory = new SharedMemory(network.channel(id), GROUP, clock, seeds.split(), TraceSink.NONE,
                    DsmConfig.DEFAULT);
            laps.add(memory.singleWriter("lap", ValueType.INT, 0L));
            memory.multiWriter("round", ValueType.INT, 0L);
            replicas.add(memory);
        }
    }

    /** Robot {@code IDS[robot]} writes {@code value} to its own slot and sends it. */
    private void write(int robot, long value) {
        laps.get(robot).set(IDS[robot], value);
        replicas.get(robot).publishPending();
    }

    @Test
    void aReplicaHoldsMemoryForTheThreeSlotsWrittenOutOfTenThousand() {
        assertThat(replicas.get(0).slotsHeld()).isZero();
        write(1, 5);
        write(2, 6);
        write(3, 7);
        clock.advanceBy(1);

        SharedMemory observer = replicas.get(0);
        assertThat(observer.slotsHeld()).isEqualTo(3);
        assertThat(laps.get(0).get(17)).isEqualTo(5L);
        assertThat(laps.get(0).get(4242)).isEqualTo(6L);
        assertThat(laps.get(0).get(9999)).isEqualTo(7L);
        assertThat(laps.get(0).get(18)).isZero();
        // Reads still see every robot's slot: the unwritten ones at their initial value.
        List<Long> all = laps.get(0).snapshot();
        assertThat(all).hasSize(GROUP);
        assertThat(all.stream().filter(lap -> lap != 0L).count()).isEqualTo(3);
        Map<String, Object> view = observer.view();
        assertThat(view).hasSize(GROUP + 1).containsEntry("lap[4242]", 6L).containsEntry("lap[0]", 0L)
                .containsEntry("round", 0L);
        assertThat(view.keySet()).startsWith("lap[0]", "lap[1]", "lap[2]");
    }

    @Test
    void aFailedEffectsFirstWriteLeavesNoSlotBehind() {
        write(1, 5);
        clock.advanceBy(1);
        laps.get(0).set(0, 9L);
        assertThat(replicas.get(0).slotsHeld()).isEqualTo(2);
        replicas.get(0).discardPending();
        assertThat(replicas.get(0).slotsHeld()).isEqualTo(1);
        assertThat(laps.get(0).get(0)).isZero();
    }

    @Test
    void antiEntropyRepairsALostWriteWithDigestsOfTheHeldSlotsOnly() {
        network.dropWhen(sent -> sent.from() == 9999 && sent.kind() == MessageKind.DSM_UPDATE && sent.to() == -1);
        write(1, 5);
        write(3, 7);
        clock.advanceBy(1);
        assertThat(laps.get(0).get(9999)).isZero();

        // Robot 0's summary reaches robot 9999, whose replica differs: they exchange digests and the value.
        network.deliverNow(0, 9999, MessageKind.DSM_DIGEST, DsmMessages.writeSummary(new DsmMessages.Summary(1, 0)));
        clock.advanceBy(1);
        clock.advanceBy(1);
        clock.advanceBy(1);

        assertThat(laps.get(0).get(9999)).isEqualTo(7L);
        assertThat(replicas.get(0).slotsHeld()).isEqualTo(2);
        long digestsFrom9999 = network.log().stream()
                .filter(sent -> sent.from() == 9999 && sent.kind() == MessageKind.DSM_DIGEST).count();
        assertThat(digestsFrom9999).as("one datagram lists robot 9999's two held slots").isEqualTo(1);
    }
}
