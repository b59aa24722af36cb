package org.starl.runtime.net;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Arrays;
import java.util.EnumSet;
import java.util.Set;
import net.jqwik.api.Example;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import net.jqwik.api.constraints.Size;

class FrameCodecPropertyTest {
    private static final int GROUP = 77;
    private static final GroupKey KEY = GroupKey.fromPassphrase("frame codec properties");
    /** Reasons a corrupted frame may get: anything but acceptance and the replay check, which comes after the tag. */
    private static final Set<RejectReason> CORRUPTION_REASONS = EnumSet.complementOf(
            EnumSet.of(RejectReason.REPLAYED, RejectReason.MALFORMED_PAYLOAD));

    /** A receiver id other than {@code senderId}. */
    private static int otherThan(int senderId) {
        return (senderId + 1) & FrameCodec.MAX_PARTICIPANT_ID;
    }

    @Property
    void decodingAnEncodedFrameGivesItBack(@ForAll MessageKind kind,
                                           @ForAll @IntRange(min = 0, max = 65_535) int senderId,
                                           @ForAll long sequence,
                                           @ForAll @Size(max = FrameCodec.MAX_PAYLOAD_BYTES) byte[] payload) {
        byte[] datagram = new FrameCodec(GROUP, KEY, senderId).encode(kind, sequence, payload);

        DecodeResult result = new FrameCodec(GROUP, KEY, otherThan(senderId)).decode(datagram);

        assertThat(datagram).hasSize(FrameCodec.OVERHEAD_BYTES + payload.length);
        assertThat(result).isEqualTo(new DecodeResult.Accepted(new Frame(kind, GROUP, senderId, sequence, payload)));
    }

    @Property
    void arbitraryBytesAreRejectedWithoutThrowing(@ForAll @Size(max = 1600) byte[] datagram) {
        assertThat(new FrameCodec(GROUP, KEY, 1).decode(datagram)).isInstanceOf(DecodeResult.Rejected.class);
    }

    @Property
    void junkBehindAPlausibleHeaderIsRejectedWithoutThrowing(@ForAll MessageKind kind,
                                                             @ForAll @Size(max = 1500) byte[] rest) {
        // Magic, version, kind and group right, so that decoding gets past the first checks.
        byte[] datagram = new byte[8 + rest.length];
        datagram[0] = FrameCodec.MAGIC_0;
        datagram[1] = FrameCodec.MAGIC_1;
        datagram[2] = FrameCodec.VERSION;
        datagram[3] = (byte) kind.code();
        datagram[7] = GROUP;
        System.arraycopy(rest, 0, datagram, 8, rest.length);
        assertThat(new FrameCodec(GROUP, KEY, 1).decode(datagram)).isInstanceOf(DecodeResult.Rejected.class);
    }

    @Property(tries = 200)
    void everyTruncationOfAValidFrameIsRejectedAsTruncated(@ForAll MessageKind kind, @ForAll long sequence,
                                                           @ForAll @Size(max = 200) byte[] payload) {
        byte[] datagram = new FrameCodec(GROUP, KEY, 1).encode(kind, sequence, payload);
        FrameCodec receiver = new FrameCodec(GROUP, KEY, 2);
        for (int length = 0; length < datagram.length; length++) {
            assertThat(receiver.decode(datagram, length)).as("first %d bytes", length)
                    .isEqualTo(DecodeResult.Rejected.of(RejectReason.TRUNCATED));
            assertThat(receiver.decode(Arrays.copyOf(datagram, length))).as("copy of %d bytes", length)
                    .isEqualTo(DecodeResult.Rejected.of(RejectReason.TRUNCATED));
        }
        assertThat(receiver.decode(datagram)).isInstanceOf(DecodeResult.Accepted.class);
    }

    @Property
    void flippingAnyBitGetsTheFrameRejectedBeforeTheReplayCheck(
            @ForAll MessageKind kind, @ForAll @IntRange(min = 0, max = 65_534) int senderId, @ForAll long sequence,
            @ForAll @Size(max = 300) byte[] payload, @ForAll @IntRange(min = 0, max = Integer.MAX_VALUE) int bitChoice) {
        byte[] datagram = new FrameCodec(GROUP, KEY, senderId).encode(kind, sequence, payload);
        int bit = bitChoice % (datagram.length * 8);
        byte[] corrupted = datagram.clone();
        corrupted[bit / 8] ^= (byte) (1 << (bit % 8));
        FrameCodec receiver = new FrameCodec(GROUP, KEY, FrameCodec.MAX_PARTICIPANT_ID);

        DecodeResult result = receiver.decode(corrupted);

        assertThat(result).isInstanceOf(DecodeResult.Rejected.class);
        assertThat(((DecodeResult.Rejected) result).reason()).isIn(CORRUPTION_REASONS);
        // The corrupted copy must not have used up the genuine frame's sequence number.
        assertThat(receiver.decode(datagram)).isInstanceOf(DecodeResult.Accepted.class);
    }

    @Example
    void flippingEachBitOfOneFrameInTurnGetsItRejected() {
        byte[] datagram = new FrameCodec(GROUP, KEY, 3).encode(MessageKind.DSM_UPDATE, 0x1234_5678_9ABCL, new byte[] {1, 2, 3});
        FrameCodec receiver = new FrameCodec(GROUP, KEY, 4);
        for (int bit = 0; bit < datagram.length * 8; bit++) {
            byte[] corrupted = datagram.clone();
            corrupted[bit / 8] ^= (byte) (1 << (bit % 8));
            DecodeResult result = receiver.decode(corrupted);
            assertThat(result).as("bit %d", bit).isInstanceOf(DecodeResult.Rejected.class);
            assertThat(((DecodeResult.Rejected) result).reason()).as("bit %d", bit).isIn(CORRUPTION_REASONS);
        }
    }
}
