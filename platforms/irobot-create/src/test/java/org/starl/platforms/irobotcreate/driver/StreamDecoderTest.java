package org.starl.platforms.irobotcreate.driver;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.util.ArrayList;
import java.util.List;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.constraints.IntRange;
import org.junit.jupiter.api.Test;
import org.starl.runtime.util.Lists;

/** The stream decoder on the spec's vector, split anywhere, behind and between garbage, with bad checksums. */
class StreamDecoderTest {
    private static final int[] VECTOR = {19, 5, 29, 2, 25, 13, 0, 163};
    private static final SensorFrame VECTOR_FRAME = SensorFrame.builder()
            .put(SensorPacket.CLIFF_FRONT_LEFT_SIGNAL, 537).put(SensorPacket.VIRTUAL_WALL, 0).build();

    private final List<SensorFrame> frames = new ArrayList<>();
    private final StreamDecoder decoder = new StreamDecoder(frames::add);

    private static byte[] bytes(int... values) {
        byte[] out = new byte[values.length];
        for (int i = 0; i < values.length; i++) {
            out[i] = (byte) values[i];
        }
        return out;
    }

    @Test
    void decodesTheSpecsVector() {
        decoder.accept(bytes(VECTOR));
        assertThat(frames).containsExactly(VECTOR_FRAME);
        assertThat(frames.get(0).value(SensorPacket.CLIFF_FRONT_LEFT_SIGNAL)).isEqualTo(0x0219);
        assertThat(frames.get(0).packets()).containsExactly(SensorPacket.CLIFF_FRONT_LEFT_SIGNAL, SensorPacket.VIRTUAL_WALL);
        assertThat(decoder.discardedBytes()).isZero();
        assertThat(decoder.pendingBytes()).isZero();
    }

    @Test
    void decodesAFrameSplitAtEveryByteBoundary() {
        byte[] vector = bytes(VECTOR);
        for (int split = 0; split <= vector.length; split++) {
            frames.clear();
            StreamDecoder fresh = new StreamDecoder(frames::add);
            fresh.accept(vector, 0, split);
            assertThat(frames).as("nothing before the last byte, split at %d", split).hasSize(split == vector.length ? 1 : 0);
            fresh.accept(vector, split, vector.length - split);
            assertThat(frames).as("split at %d", split).containsExactly(VECTOR_FRAME);
        }
    }

    @Test
    void decodesAFrameFedOneByteAtATime() {
        for (int b : VECTOR) {
            decoder.accept(b);
        }
        decoder.accept(bytes(VECTOR));
        assertThat(frames).containsExactly(VECTOR_FRAME, VECTOR_FRAME);
    }

    @Test
    void skipsGarbageBeforeAndBetweenFrames() {
        // Garbage with a false header (19) inside, and a false header whose N would swallow the next frame.
        decoder.accept(bytes(0, 255, 19, 3, 7, 1, 200, 42));
        decoder.accept(bytes(VECTOR));
        decoder.accept(bytes(19, 200, 1, 2, 3));
        decoder.accept(bytes(VECTOR));
        decoder.accept(bytes(7, 19));
        decoder.accept(bytes(VECTOR));
        assertThat(frames).containsExactly(VECTOR_FRAME, VECTOR_FRAME, VECTOR_FRAME);
        assertThat(decoder.discardedBytes()).isEqualTo(8 + 5 + 2);
    }

    @Test
    void aFalseHeaderWithALongLengthIsRejectedAtOnceWhenTheStreamIsKnown() {
        decoder.expect(Lists.of(SensorPacket.CLIFF_FRONT_LEFT_SIGNAL, SensorPacket.VIRTUAL_WALL));
        decoder.accept(bytes(19, 200));
        decoder.accept(bytes(VECTOR));
        assertThat(frames).containsExactly(VECTOR_FRAME);
        assertThat(decoder.pendingBytes()).isZero();
    }

    @Test
    void aFalseHeaderWhoseLengthIsNotYetFilledIsRejectedByItsFirstBytes() {
        // N = 200 is not complete, but packet 1 does not exist: the frames behind it are not held back.
        decoder.accept(bytes(19, 200, 1));
        decoder.accept(bytes(VECTOR));
        assertThat(frames).containsExactly(VECTOR_FRAME);
    }

    @Test
    void aFalseHeaderJustBeforeAFrameIsRuledOutByTheFramesOwnBytes() {
        // Read from the false 19, packet 7's data byte is the real 19 and then id 5 does not exist.
        decoder.accept(bytes(19, 40, 7));
        decoder.accept(bytes(VECTOR));
        assertThat(frames).containsExactly(VECTOR_FRAME);
        assertThat(decoder.pendingBytes()).isZero();
    }

    @Test
    void rejectsABadChecksumAndResynchronises() {
        decoder.accept(bytes(19, 5, 29, 2, 25, 13, 0, 164));
        assertThat(frames).isEmpty();
        assertThat(decoder.badChecksums()).isEqualTo(1);
        decoder.accept(bytes(VECTOR));
        assertThat(frames).containsExactly(VECTOR_FRAME);
    }

    @Test
    void findsAFrameThatStartsInsideARejectedOne() {
        // A damaged frame whose data hold a 19 that starts the real one.
        decoder.accept(bytes(19, 9, 99));
        decoder.accept(bytes(VECTOR));
        assertThat(frames).containsExactly(VECTOR_FRAME);
    }

    @Test
    void rejectsFramesWithUnknownPacketsOrUnexpectedContents() {
        // Checksum right, but packet 99 does not exist.
        decoder.accept(bytes(19, 2, 99, 0, 136));
        assertThat(frames).isEmpty();
        assertThat(decoder.malformed()).isEqualTo(1);
        decoder.expect(Lists.of(SensorPacket.VOLTAGE));
        SensorFrame other = SensorFrame.builder().put(SensorPacket.DISTANCE, 7).build();
        decoder.accept(OpenInterface.streamFrame(other));
        assertThat(frames).isEmpty();
        SensorFrame voltage = SensorFrame.builder().put(SensorPacket.VOLTAGE, 15123).build();
        decoder.accept(OpenInterface.streamFrame(voltage));
        assertThat(frames).containsExactly(voltage);
    }

    @Property(tries = 200)
    void everyFrameIsFoundAmongGarbageThatHoldsNoHeader(@ForAll("frames") List<SensorFrame> sent,
                                                         @ForAll("garbage") List<byte[]> garbage,
                                                         @ForAll @IntRange(min = 1, max = 40) int chunk) {
        ByteArrayOutputStream wire = new ByteArrayOutputStream();
        for (int i = 0; i < sent.size(); i++) {
            byte[] noise = garbage.get(i % garbage.size());
            wire.write(noise, 0, noise.length);
            byte[] frame = OpenInterface.streamFrame(sent.get(i));
            wire.write(frame, 0, frame.length);
        }
        byte[] all = wire.toByteArray();
        List<SensorFrame> received = new ArrayList<>();
        StreamDecoder fresh = new StreamDecoder(received::add);
        for (int at = 0; at < all.length; at += chunk) {
            fresh.accept(all, at, Math.min(chunk, all.length - at));
        }
        assertThat(received).isEqualTo(sent);
    }

    @Provide
    Arbitrary<List<SensorFrame>> frames() {
        Arbitrary<SensorPacket> packet = Arbitraries.of(SensorPacket.class);
        Arbitrary<SensorFrame> frame = packet.list().ofMinSize(1).ofMaxSize(10).uniqueElements().flatMap(packets ->
                Arbitraries.integers().between(0, 65535).list().ofSize(packets.size()).map(values -> {
                    SensorFrame.Builder builder = SensorFrame.builder();
                    for (int i = 0; i < packets.size(); i++) {
                        SensorPacket p = packets.get(i);
                        byte[] data = new byte[2];
                        p.encode(values.get(i), data, 0);
                        builder.put(p, p.decode(data, 0));
                    }
                    return builder.build();
                }));
        return frame.list().ofMinSize(1).ofMaxSize(8);
    }

    @Provide
    Arbitrary<List<byte[]>> garbage() {
        Arbitrary<byte[]> chunk = Arbitraries.bytes().filter(b -> b != 19).array(byte[].class).ofMaxSize(12);
        return Combinators.combine(chunk, chunk).as(Lists::of);
    }
}
