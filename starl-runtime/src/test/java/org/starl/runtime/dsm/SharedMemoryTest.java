package org.starl.runtime.dsm;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.starl.runtime.error.StarlRuntimeError;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.net.MessageKind;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.ManualClock;
import org.starl.runtime.trace.TraceSink;

class SharedMemoryTest {
    private static final int ROBOTS = 3;
    private final ManualClock clock = new ManualClock();
    private final DirectChannels network = new DirectChannels(clock, ROBOTS);
    private final List<String> sharedEvents = new ArrayList<>();
    private final List<SharedMemory> replicas = new ArrayList<>();
    private final List<SwVariable<ItemPosition>> pos = new ArrayList<>();
    private final List<MwVariable<Long>> index = new ArrayList<>();

    SharedMemoryTest() {
        RandomSource seeds = RandomSource.seeded(5);
        for (int id = 0; id < ROBOTS; id++) {
            int robot = id;
            TraceSink trace = new TraceSink() {
                @Override
                public void shared(long t, String name, int owner, Object value) {
                    sharedEvents.add(robot + ":" + name + "[" + owner + "]=" + value);
                }
            };
            SharedMemory memory = new SharedMemory(network.channel(id), ROBOTS, clock, seeds.split(), trace, DsmConfig.DEFAULT);
            pos.add(memory.singleWriter("pos", ValueType.POSITION, ItemPosition.ORIGIN));
            index.add(memory.multiWriter("sharedIndex", ValueType.INT, 0L));
            replicas.add(memory);
        }
    }

    @Test
    void aWriteIsVisibleLocallyAtOnceAndElsewhereAfterDelivery() {
        pos.get(1).set(1, ItemPosition.of(10, 20));
        assertThat(pos.get(1).get(1)).isEqualTo(ItemPosition.of(10, 20));
        assertThat(pos.get(0).get(1)).isEqualTo(ItemPosition.ORIGIN);
        replicas.get(1).publishPending();
        clock.advanceBy(1);
        assertThat(pos.get(0).get(1)).isEqualTo(ItemPosition.of(10, 20));
        assertThat(pos.get(2).snapshot()).containsExactly(ItemPosition.ORIGIN, ItemPosition.of(10, 20), ItemPosition.ORIGIN);
    }

    @Test
    void theWritesOfOneEffectTravelAsOneUpdate() {
        pos.get(0).set(0, ItemPosition.of(1, 1));
        index.get(0).set(4L);
        pos.get(0).set(0, ItemPosition.of(2, 2));
        replicas.get(0).publishPending();
        assertThat(network.log()).hasSize(1);
        assertThat(network.log().get(0).kind()).isEqualTo(MessageKind.DSM_UPDATE);
        assertThat(DsmMessages.readUpdate(network.log().get(0).payload())).hasSize(2);
        clock.advanceBy(1);
        assertThat(pos.get(2).get(0)).isEqualTo(ItemPosition.of(2, 2));
        assertThat(index.get(2).get()).isEqualTo(4L);
    }

    @Test
    void aRobotWritesOnlyItsOwnSlot() {
        assertThatThrownBy(() -> pos.get(0).set(2, ItemPosition.ORIGIN))
                .isInstanceOf(StarlRuntimeError.class)
                .hasMessage("robot 0 cannot write pos[2]: a sharedsw slot is written only by its owner, "
                        + "so this robot may write pos[0] alone");
        assertThatThrownBy(() -> pos.get(0).get(3))
                .isInstanceOf(StarlRuntimeError.class)
                .hasMessageContaining("pos[3] does not exist: the robots are numbered 0..2");
    }

    @Test
    void aFailedEffectLeavesNoSharedTrace() {
        pos.get(0).set(0, ItemPosition.of(5, 5));
        index.get(0).set(9L);
        replicas.get(0).discardPending();
        replicas.get(0).publishPending();
        assertThat(pos.get(0).get(0)).isEqualTo(ItemPosition.ORIGIN);
        assertThat(index.get(0).get()).isZero();
        assertThat(network.log()).isEmpty();
        assertThat(sharedEvents).isEmpty();
    }

    @Test
    void rewritingTheSameSingleWriterValueSendsNothing() {
        pos.get(0).set(0, ItemPosition.of(5, 5));
        replicas.get(0).publishPending();
        pos.get(0).set(0, ItemPosition.of(5, 5));
        replicas.get(0).publishPending();
        assertThat(network.log()).hasSize(1);
    }

    @Test
    void concurrentMultiWriterWritesResolveTheSameEverywhere() {
        index.get(0).set(1L);
        index.get(2).set(2L);
        replicas.get(0).publishPending();
        replicas.get(2).publishPending();
        clock.advanceBy(1);
        // Same physical millisecond, same logical count: the higher writer id wins.
        assertThat(List.of(index.get(0).get(), index.get(1).get(), index.get(2).get())).containsOnly(2L);
    }

    @Test
    void aWriteCausallyAfterAnotherWinsEvenFromALowerId() {
        index.get(2).set(2L);
        replicas.get(2).publishPending();
        clock.advanceBy(1);
        index.get(0).set(index.get(0).get() + 1);
        replicas.get(0).publishPending();
        clock.advanceBy(1);
        assertThat(List.of(index.get(0).get(), index.get(1).get(), index.get(2).get())).containsOnly(3L);
    }

    @Test
    void valuesOfTheWrongTypeAndSlotsStampedByOthersAreRejected() {
        List<DsmMessages.Entry> forged = List.of(
                new DsmMessages.Entry(new SlotKey("pos", 1), new Stamp(7, 2), ItemPosition.of(9, 9)),
                new DsmMessages.Entry(new SlotKey("sharedIndex", -1), new Stamp(7, 2), "not an Int"),
                new DsmMessages.Entry(new SlotKey("nosuch", -1), new Stamp(7, 2), 1L));
        network.deliverNow(2, 0, MessageKind.DSM_UPDATE, encode(forged));
        assertThat(pos.get(0).get(1)).isEqualTo(ItemPosition.ORIGIN);
        assertThat(index.get(0).get()).isZero();
        assertThat(replicas.get(0).stats().entriesRejected()).isEqualTo(2);
        assertThat(replicas.get(0).stats().unknownVariables()).isEqualTo(1);
    }

    @Test
    void antiEntropyRepairsLostUpdates() {
        network.dropWhen(sent -> sent.kind() == MessageKind.DSM_UPDATE && sent.to() == -1);
        pos.get(1).set(1, ItemPosition.of(100, 200));
        index.get(2).set(42L);
        replicas.get(1).publishPending();
        replicas.get(2).publishPending();
        clock.advanceBy(10);
        assertThat(pos.get(0).get(1)).isEqualTo(ItemPosition.ORIGIN);
        replicas.forEach(SharedMemory::start);
        clock.advanceBy(2_000_000);
        for (int id = 0; id < ROBOTS; id++) {
            assertThat(pos.get(id).get(1)).isEqualTo(ItemPosition.of(100, 200));
            assertThat(index.get(id).get()).isEqualTo(42L);
        }
        assertThat(replicas.get(0).stats().digestsSent()).isPositive();
    }

    @Test
    void digestsOfManySlotsAreSplitIntoDatagramsThatFit() {
        int robots = 400;
        DirectChannels big = new DirectChannels(clock, robots);
        List<SharedMemory> memories = new ArrayList<>();
        List<SwVariable<ItemPosition>> slots = new ArrayList<>();
        RandomSource seeds = RandomSource.seeded(9);
        for (int id = 0; id < robots; id++) {
            SharedMemory memory = new SharedMemory(big.channel(id), robots, clock, seeds.split(), TraceSink.NONE,
                    DsmConfig.DEFAULT);
            slots.add(memory.singleWriter("pos", ValueType.POSITION, ItemPosition.ORIGIN));
            memories.add(memory);
        }
        big.dropWhen(sent -> sent.to() == -1);
        for (int id = 0; id < robots; id++) {
            slots.get(id).set(id, ItemPosition.of(id, id));
            memories.get(id).publishPending();
        }
        memories.forEach(SharedMemory::start);
        clock.advanceBy(20_000_000);
        for (DirectChannels.Sent sent : big.log()) {
            assertThat(sent.payload().length).isLessThanOrEqualTo(DsmConfig.DEFAULT.maxPayloadBytes());
        }
        for (int id = 0; id < robots; id += 37) {
            assertThat(slots.get(id).snapshot()).isEqualTo(slots.get(0).snapshot());
        }
        assertThat(slots.get(5).get(399)).isEqualTo(ItemPosition.of(399, 399));
    }

    @Test
    void sharedValuesTooLargeForADatagramAreARuntimeError() {
        MwVariable<String> text = replicas.get(0).multiWriter("text", ValueType.STRING, "");
        String huge = String.join("", Collections.nCopies(2000, "x"));
        assertThatThrownBy(() -> text.set(huge)).isInstanceOf(StarlRuntimeError.class)
                .hasMessageContaining("too large to share");
    }

    @Test
    void traceReportsChangesAtEachRobot() {
        index.get(1).set(7L);
        replicas.get(1).publishPending();
        clock.advanceBy(1);
        assertThat(sharedEvents).containsExactly("1:sharedIndex[-1]=7", "0:sharedIndex[-1]=7", "2:sharedIndex[-1]=7");
    }

    private static byte[] encode(List<DsmMessages.Entry> entries) {
        org.starl.runtime.codec.ByteWriter out = new org.starl.runtime.codec.ByteWriter(64);
        DsmMessages.writeUpdateHeader(out, entries.size());
        String previous = null;
        for (DsmMessages.Entry entry : entries) {
            DsmMessages.writeEntry(out, entry, previous);
            previous = entry.key().name();
        }
        return out.toByteArray();
    }

    @Test
    void replicasInAgreementExchangeOnlySummaries() {
        pos.get(1).set(1, ItemPosition.of(100, 200));
        index.get(2).set(42L);
        replicas.get(1).publishPending();
        replicas.get(2).publishPending();
        replicas.forEach(SharedMemory::start);
        clock.advanceBy(1_000_000);
        int before = network.log().size();
        clock.advanceBy(5_000_000);
        List<DirectChannels.Sent> later = network.log().subList(before, network.log().size());
        assertThat(later).isNotEmpty().allSatisfy(sent -> {
            assertThat(sent.kind()).isEqualTo(MessageKind.DSM_DIGEST);
            assertThat(DsmMessages.isSummary(sent.payload())).isTrue();
            assertThat(sent.payload().length).isLessThanOrEqualTo(11);
        });
    }

    @Test
    void aSummaryThatDiffersStartsARepair() {
        network.dropWhen(sent -> sent.kind() == MessageKind.DSM_UPDATE && sent.to() == -1);
        index.get(0).set(7L);
        replicas.get(0).publishPending();
        assertThat(index.get(1).get()).isZero();
        network.deliverNow(1, 0, MessageKind.DSM_DIGEST,
                DsmMessages.writeSummary(new DsmMessages.Summary(0, 0)));
        clock.advanceBy(1);
        assertThat(index.get(1).get()).isEqualTo(7L);
    }
}
