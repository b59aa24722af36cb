package org.starl.runtime.dsm;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatCode;

import java.util.ArrayList;
import java.util.List;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.constraints.Size;
import org.starl.runtime.codec.ByteReader;
import org.starl.runtime.codec.ByteWriter;
import org.starl.runtime.codec.MalformedPayloadException;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.net.MessageKind;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.ManualClock;
import org.starl.runtime.trace.TraceSink;

class DsmPropertiesTest {
    private static final int WRITERS = 3;
    /** Robot WRITERS is a replica that only receives. */
    private static final int ROBOTS = WRITERS + 1;

    /** One write: which robot, to the sw slot or the mw variable, what value, how long after the last. */
    record Write(int robot, boolean singleWriter, long value, int delayMicros) {
    }

    @Provide
    Arbitrary<List<Write>> writes() {
        Arbitrary<Write> write = Combinators.combine(
                Arbitraries.integers().between(0, WRITERS - 1),
                Arbitraries.of(true, false),
                Arbitraries.longs().between(-5, 5),
                Arbitraries.of(0, 0, 300, 1500))
                .as(Write::new);
        return write.list().ofMinSize(1).ofMaxSize(40);
    }

    @Provide
    Arbitrary<Object> values() {
        Arbitrary<Object> scalar = Arbitraries.oneOf(
                Arbitraries.longs().map(v -> (Object) v),
                Arbitraries.doubles().map(v -> (Object) v),
                Arbitraries.of(Double.NaN, Double.NEGATIVE_INFINITY, -0.0).map(v -> (Object) v),
                Arbitraries.of(true, false).map(v -> (Object) v),
                Arbitraries.strings().withCharRange('\u0000', '\ud7ff').ofMaxLength(40).map(v -> (Object) v),
                Combinators.combine(Arbitraries.doubles(), Arbitraries.doubles(), Arbitraries.doubles())
                        .as(ItemPosition::new).map(v -> (Object) v));
        return Arbitraries.oneOf(scalar, scalar.list().ofMaxSize(5).map(List::copyOf));
    }

    @Property
    void valuesRoundTrip(@ForAll("values") Object value) {
        ByteWriter out = new ByteWriter(16);
        ValueCodec.write(out, value);
        ByteReader in = new ByteReader(out.toByteArray());
        assertThat(ValueCodec.read(in)).isEqualTo(value);
        assertThat(in.atEnd()).isTrue();
    }

    @Property
    void updatesAndDigestsRoundTrip(@ForAll("values") Object value, @ForAll long major, @ForAll boolean echo) {
        long stampMajor = major & Long.MAX_VALUE;
        DsmMessages.Entry first = new DsmMessages.Entry(new SlotKey("a", 3), new Stamp(stampMajor, 3), value);
        DsmMessages.Entry second = new DsmMessages.Entry(new SlotKey("a", -1), new Stamp(1, 0), 5L);
        ByteWriter update = new ByteWriter(16);
        DsmMessages.writeUpdateHeader(update, 2);
        DsmMessages.writeEntry(update, first, null);
        DsmMessages.writeEntry(update, second, "a");
        assertThat(DsmMessages.readUpdate(update.toByteArray())).containsExactly(first, second);

        ByteWriter digest = new ByteWriter(16);
        SlotKey from = new SlotKey("a", -1);
        SlotKey to = new SlotKey("z", 7);
        DsmMessages.writeDigestHeader(digest, echo, from, to, 1);
        DsmMessages.writeVersion(digest, new DsmMessages.Version(first.key(), first.stamp()), null);
        DsmMessages.Digest read = DsmMessages.readDigest(digest.toByteArray());
        assertThat(read.echo()).isEqualTo(echo);
        assertThat(read.from()).isEqualTo(from);
        assertThat(read.to()).isEqualTo(to);
        assertThat(read.versions()).containsExactly(new DsmMessages.Version(first.key(), first.stamp()));
    }

    @Property
    void randomBytesNeverThrowAnythingButMalformedPayload(@ForAll @Size(max = 64) byte[] bytes) {
        assertThatCode(() -> {
            try {
                DsmMessages.readUpdate(bytes);
            } catch (MalformedPayloadException expected) {
                // the one exception a payload may cause
            }
            try {
                DsmMessages.readDigest(bytes);
            } catch (MalformedPayloadException expected) {
                // likewise
            }
        }).doesNotThrowAnyException();
    }

    @Property
    void truncatedUpdatesAreMalformedNeverMisread(@ForAll("values") Object value) {
        ByteWriter out = new ByteWriter(16);
        DsmMessages.writeUpdateHeader(out, 1);
        DsmMessages.writeEntry(out, new DsmMessages.Entry(new SlotKey("v", -1), new Stamp(9, 1), value), null);
        byte[] whole = out.toByteArray();
        for (int length = 0; length < whole.length; length++) {
            byte[] cut = java.util.Arrays.copyOf(whole, length);
            assertThatCode(() -> DsmMessages.readUpdate(cut)).isInstanceOf(MalformedPayloadException.class);
        }
    }

    /** The writers run their writes without hearing each other; every update they sent is kept. */
    private static List<DirectChannels.Sent> runWriters(List<Write> writes, List<Long> lastSw) {
        ManualClock clock = new ManualClock(1_000_000);
        DirectChannels network = new DirectChannels(clock, ROBOTS);
        network.dropWhen(sent -> true);
        RandomSource seeds = RandomSource.seeded(1);
        List<SwVariable<Long>> sw = new ArrayList<>();
        List<MwVariable<Long>> mw = new ArrayList<>();
        List<SharedMemory> memories = new ArrayList<>();
        for (int id = 0; id < WRITERS; id++) {
            SharedMemory memory = new SharedMemory(network.channel(id), ROBOTS, clock, seeds.split(), TraceSink.NONE,
                    DsmConfig.DEFAULT);
            sw.add(memory.singleWriter("s", ValueType.INT, 0L));
            mw.add(memory.multiWriter("m", ValueType.INT, 0L));
            memories.add(memory);
        }
        for (Write write : writes) {
            clock.advanceBy(write.delayMicros());
            if (write.singleWriter()) {
                sw.get(write.robot()).set(write.robot(), write.value());
                lastSw.set(write.robot(), write.value());
            } else {
                mw.get(write.robot()).set(write.value());
            }
            memories.get(write.robot()).publishPending();
        }
        return network.log();
    }

    private static SharedMemory observer(DirectChannels network) {
        SharedMemory memory = new SharedMemory(network.channel(WRITERS), ROBOTS, new ManualClock(), RandomSource.seeded(2),
                TraceSink.NONE, DsmConfig.DEFAULT);
        memory.singleWriter("s", ValueType.INT, 0L);
        memory.multiWriter("m", ValueType.INT, 0L);
        return memory;
    }

    @Property
    void anyOrderOrDuplicationOfTheSameUpdatesGivesTheSameValues(@ForAll("writes") List<Write> writes,
                                                                   @ForAll long seed) {
        List<Long> lastSw = new ArrayList<>(List.of(0L, 0L, 0L, 0L));
        List<DirectChannels.Sent> updates = runWriters(writes, lastSw);
        DirectChannels network = new DirectChannels(new ManualClock(), ROBOTS);
        SharedMemory inOrder = observer(network);
        SharedMemory shuffled = new SharedMemory(new DirectChannels(new ManualClock(), ROBOTS).channel(WRITERS), ROBOTS,
                new ManualClock(), RandomSource.seeded(3), TraceSink.NONE, DsmConfig.DEFAULT);
        shuffled.singleWriter("s", ValueType.INT, 0L);
        shuffled.multiWriter("m", ValueType.INT, 0L);

        for (DirectChannels.Sent sent : updates) {
            deliver(inOrder, sent);
        }
        List<DirectChannels.Sent> scrambled = scramble(updates, RandomSource.seeded(seed));
        for (DirectChannels.Sent sent : scrambled) {
            deliver(shuffled, sent);
        }
        assertThat(shuffled.view()).isEqualTo(inOrder.view());
        for (int robot = 0; robot < WRITERS; robot++) {
            assertThat(inOrder.view().get("s[" + robot + "]")).isEqualTo(lastSw.get(robot));
        }
    }

    @Property
    void singleWriterVersionsNeverGoBackwards(@ForAll("writes") List<Write> writes, @ForAll long seed) {
        List<DirectChannels.Sent> updates = scramble(runWriters(writes, new ArrayList<>(List.of(0L, 0L, 0L, 0L))),
                RandomSource.seeded(seed));
        SharedMemory replica = observer(new DirectChannels(new ManualClock(), ROBOTS));
        Stamp[] previous = {Stamp.INITIAL, Stamp.INITIAL, Stamp.INITIAL};
        for (DirectChannels.Sent sent : updates) {
            deliver(replica, sent);
            for (int robot = 0; robot < WRITERS; robot++) {
                Stamp now = replica.stampOf("s", robot);
                assertThat(now.compareTo(previous[robot])).isGreaterThanOrEqualTo(0);
                previous[robot] = now;
            }
        }
    }

    /** A random permutation of the messages, with about a third of them sent twice. */
    private static List<DirectChannels.Sent> scramble(List<DirectChannels.Sent> messages, RandomSource random) {
        List<DirectChannels.Sent> result = new ArrayList<>(messages);
        for (DirectChannels.Sent sent : messages) {
            if (random.chance(0.3)) {
                result.add(sent);
            }
        }
        for (int i = result.size() - 1; i > 0; i--) {
            int j = random.nextInt(i + 1);
            DirectChannels.Sent swap = result.get(i);
            result.set(i, result.get(j));
            result.set(j, swap);
        }
        return result;
    }

    private static void deliver(SharedMemory replica, DirectChannels.Sent sent) {
        assertThat(sent.kind()).isEqualTo(MessageKind.DSM_UPDATE);
        replica.onUpdateForTest(sent.from(), sent.payload());
    }
}
