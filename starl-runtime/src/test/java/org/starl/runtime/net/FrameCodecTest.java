package org.starl.runtime.net;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.charset.StandardCharsets;
import java.util.Arrays;
import javax.crypto.Mac;
import javax.crypto.spec.SecretKeySpec;
import org.junit.jupiter.api.Test;

class FrameCodecTest {
    private static final int GROUP = 0x0102_0304;
    private static final GroupKey KEY = GroupKey.of(counting(32));

    private static byte[] counting(int n) {
        byte[] bytes = new byte[n];
        for (int i = 0; i < n; i++) {
            bytes[i] = (byte) i;
        }
        return bytes;
    }

    private static byte[] hex(String text) {
        String digits = text.replace(" ", "");
        byte[] bytes = new byte[digits.length() / 2];
        for (int i = 0; i < bytes.length; i++) {
            bytes[i] = (byte) Integer.parseInt(digits.substring(2 * i, 2 * i + 2), 16);
        }
        return bytes;
    }

    private static byte[] hmacSha256(byte[] key, byte[] data) throws Exception {
        Mac mac = Mac.getInstance("HmacSHA256");
        mac.init(new SecretKeySpec(key, "HmacSHA256"));
        return mac.doFinal(data);
    }

    private static RejectReason reason(DecodeResult result) {
        assertThat(result).isInstanceOf(DecodeResult.Rejected.class);
        return ((DecodeResult.Rejected) result).reason();
    }

    private static Frame frame(DecodeResult result) {
        assertThat(result).isInstanceOf(DecodeResult.Accepted.class);
        return ((DecodeResult.Accepted) result).frame();
    }

    @Test
    void aFixedFrameHasExactlyTheSpecifiedBytes() throws Exception {
        FrameCodec codec = new FrameCodec(GROUP, KEY, 7);
        long sequence = (1L << 32) | 2; // boot epoch 1, counter 2
        byte[] encoded = codec.encode(MessageKind.DSM_UPDATE, sequence, "hi".getBytes(StandardCharsets.US_ASCII));

        byte[] header = hex("534C 01 01 01020304 0007 0000000100000002 0002 6869");
        byte[] tag = Arrays.copyOf(hmacSha256(counting(32), header), 16);
        byte[] expected = Arrays.copyOf(header, header.length + 16);
        System.arraycopy(tag, 0, expected, header.length, 16);

        assertThat(encoded).hasSize(22 + 16).isEqualTo(expected);
    }

    @Test
    void theLimitsFollowFromTheLayout() {
        assertThat(FrameCodec.OVERHEAD_BYTES).isEqualTo(36);
        assertThat(FrameCodec.MAX_DATAGRAM_BYTES).isEqualTo(1400);
        assertThat(FrameCodec.MAX_PAYLOAD_BYTES).isEqualTo(1364);
        FrameCodec codec = new FrameCodec(GROUP, KEY, 1);
        assertThat(codec.encode(MessageKind.DSM_DIGEST, 1, new byte[1364])).hasSize(1400);
        assertThatThrownBy(() -> codec.encode(MessageKind.DSM_DIGEST, 1, new byte[1365]))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("1365");
    }

    @Test
    void anotherRobotOfTheGroupAcceptsAFrameOnceAndItsSenderRejectsItsOwn() {
        FrameCodec alice = new FrameCodec(GROUP, KEY, 1);
        FrameCodec bob = new FrameCodec(GROUP, KEY, 2);
        byte[] datagram = alice.encode(MessageKind.DSM_DIGEST, 42, new byte[] {9, 8, 7});

        assertThat(frame(bob.decode(datagram)))
                .isEqualTo(new Frame(MessageKind.DSM_DIGEST, GROUP, 1, 42, new byte[] {9, 8, 7}));
        assertThat(reason(bob.decode(datagram))).isEqualTo(RejectReason.REPLAYED);
        assertThat(reason(alice.decode(datagram))).isEqualTo(RejectReason.FROM_SELF);
    }

    @Test
    void aCodecKeepsReplayWindowsOnlyForTheSendersItAccepted() {
        FrameCodec receiver = new FrameCodec(GROUP, KEY, 0);
        for (int sender : new int[] {65_535, 3, 9000}) {
            byte[] datagram = new FrameCodec(GROUP, KEY, sender).encode(MessageKind.HEARTBEAT, 1, new byte[] {1});
            assertThat(frame(receiver.decode(datagram)).senderId()).isEqualTo(sender);
            assertThat(reason(receiver.decode(datagram))).isEqualTo(RejectReason.REPLAYED);
        }
        byte[] forged = new FrameCodec(GROUP, GroupKey.fromPassphrase("not the group's"), 500)
                .encode(MessageKind.HEARTBEAT, 1, new byte[] {1});
        assertThat(reason(receiver.decode(forged))).isEqualTo(RejectReason.BAD_TAG);
        assertThat(receiver.sendersKnown()).as("a window for each authentic sender, none for the forger").isEqualTo(3);
        byte[] older = new FrameCodec(GROUP, KEY, 9000).encode(MessageKind.HEARTBEAT, 2, new byte[] {1});
        assertThat(frame(receiver.decode(older)).sequence()).isEqualTo(2);
        assertThat(receiver.sendersKnown()).isEqualTo(3);
    }

    @Test
    void eachStructuralFaultHasItsReason() {
        FrameCodec sender = new FrameCodec(GROUP, KEY, 1);
        byte[] good = sender.encode(MessageKind.DSM_UPDATE, 5, new byte[] {1, 2, 3, 4});

        assertThat(reason(decodeFresh(withByte(good, 0, 0x54)))).isEqualTo(RejectReason.BAD_MAGIC);
        assertThat(reason(decodeFresh(withByte(good, 1, 0x00)))).isEqualTo(RejectReason.BAD_MAGIC);
        assertThat(reason(decodeFresh(withByte(good, 2, 2)))).isEqualTo(RejectReason.UNSUPPORTED_VERSION);
        assertThat(reason(decodeFresh(withByte(good, 3, 0x7F)))).isEqualTo(RejectReason.UNKNOWN_KIND);
        assertThat(reason(decodeFresh(withByte(good, 7, 0x05)))).isEqualTo(RejectReason.WRONG_GROUP);
        assertThat(reason(decodeFresh(withByte(good, 19, 5)))).isEqualTo(RejectReason.TRUNCATED);
        assertThat(reason(decodeFresh(withByte(good, 19, 3)))).isEqualTo(RejectReason.BAD_LENGTH);
        assertThat(reason(decodeFresh(withByte(withByte(good, 18, 0x05), 19, 0x55)))).isEqualTo(RejectReason.BAD_LENGTH);
        assertThat(reason(decodeFresh(Arrays.copyOf(good, good.length + 1)))).isEqualTo(RejectReason.BAD_LENGTH);
        assertThat(reason(decodeFresh(withByte(good, 21, 0x22)))).isEqualTo(RejectReason.BAD_TAG);
        assertThat(reason(decodeFresh(withByte(good, good.length - 1, good[good.length - 1] ^ 1)))).isEqualTo(RejectReason.BAD_TAG);
        assertThat(reason(decodeFresh(Arrays.copyOf(good, 35)))).isEqualTo(RejectReason.TRUNCATED);
        assertThat(reason(decodeFresh(null))).isEqualTo(RejectReason.TRUNCATED);
        assertThat(frame(decodeFresh(good)).payload()).containsExactly(1, 2, 3, 4);
    }

    private static DecodeResult decodeFresh(byte[] datagram) {
        return new FrameCodec(GROUP, KEY, 2).decode(datagram);
    }

    private static byte[] withByte(byte[] original, int index, int value) {
        byte[] copy = original.clone();
        copy[index] = (byte) value;
        return copy;
    }

    @Test
    void codecsSharingATagMemoDecideExactlyAsCodecsWithout() {
        TagMemo memo = new TagMemo(KEY);
        FrameCodec sender = new FrameCodec(GROUP, KEY, 1);
        FrameCodec first = new FrameCodec(GROUP, KEY, 2, memo);
        FrameCodec second = new FrameCodec(GROUP, KEY, 3, memo);
        byte[] datagram = sender.encode(MessageKind.DSM_UPDATE, 7, new byte[] {1, 2, 3});
        assertThat(frame(first.decode(datagram)).payload()).containsExactly(1, 2, 3);
        assertThat(frame(second.decode(datagram)).payload()).containsExactly(1, 2, 3);
        // Each keeps its own replay window.
        assertThat(reason(second.decode(datagram))).isEqualTo(RejectReason.REPLAYED);
        // A forgery under another key, and a tampered copy of a verified frame, are still caught.
        FrameCodec forger = new FrameCodec(GROUP, GroupKey.fromPassphrase("not the group's passphrase"), 1);
        assertThat(reason(first.decode(forger.encode(MessageKind.DSM_UPDATE, 8, new byte[] {1, 2, 3}))))
                .isEqualTo(RejectReason.BAD_TAG);
        byte[] tampered = Arrays.copyOf(datagram, datagram.length);
        tampered[FrameCodec.HEADER_BYTES] ^= 1;
        assertThat(reason(new FrameCodec(GROUP, KEY, 4, memo).decode(tampered))).isEqualTo(RejectReason.BAD_TAG);
    }

    @Test
    void whatACodecSharingTheMemoSendsIsKnownValidToItsRecipientsAndNothingElseIs() {
        TagMemo memo = new TagMemo(KEY);
        FrameCodec sender = new FrameCodec(GROUP, KEY, 1, memo);
        byte[] datagram = sender.encode(MessageKind.DSM_UPDATE, 7, new byte[] {1, 2, 3});
        // Known by its bytes: the copy the radio delivers is known too, and needs no tag computed.
        assertThat(memo.verified(datagram.clone(), datagram.length)).isTrue();
        byte[] delivered = datagram.clone();
        assertThat(frame(new FrameCodec(GROUP, KEY, 2, memo).decode(delivered)).payload()).containsExactly(1, 2, 3);
        assertThat(frame(new FrameCodec(GROUP, KEY, 4, memo).decode(delivered)).payload()).containsExactly(1, 2, 3);
        // A frame changed after it was sent, its tag kept, is a forgery: the memo kept a copy of the frame as sent.
        datagram[FrameCodec.HEADER_BYTES] ^= 1;
        assertThat(memo.verified(datagram, datagram.length)).isFalse();
        assertThat(reason(new FrameCodec(GROUP, KEY, 3, memo).decode(datagram))).isEqualTo(RejectReason.BAD_TAG);
        assertThat(reason(new FrameCodec(GROUP, KEY, 3).decode(datagram))).isEqualTo(RejectReason.BAD_TAG);
    }

    @Test
    void aTagMemoServesOnlyItsOwnKey() {
        assertThatThrownBy(() -> new FrameCodec(GROUP, GroupKey.fromPassphrase("another"), 2, new TagMemo(KEY)))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("another key");
    }

    @Test
    void aWrongKeyGivesABadTagAndLeavesTheReplayWindowAlone() {
        FrameCodec receiver = new FrameCodec(GROUP, KEY, 2);
        FrameCodec forger = new FrameCodec(GROUP, GroupKey.fromPassphrase("not the group's passphrase"), 1);
        FrameCodec member = new FrameCodec(GROUP, KEY, 1);

        assertThat(reason(receiver.decode(forger.encode(MessageKind.DSM_UPDATE, 1000, new byte[0]))))
                .isEqualTo(RejectReason.BAD_TAG);
        // Had the forged sequence 1000 entered robot 1's window, sequence 10 would now be too old.
        assertThat(frame(receiver.decode(member.encode(MessageKind.DSM_UPDATE, 10, new byte[0]))).sequence())
                .isEqualTo(10);
    }

    @Test
    void aSequenceTooFarBelowTheHighestIsRejectedAsReplayed() {
        FrameCodec sender = new FrameCodec(GROUP, KEY, 1);
        FrameCodec receiver = new FrameCodec(GROUP, KEY, 2);
        assertThat(receiver.decode(sender.encode(MessageKind.DSM_UPDATE, 100, new byte[0])))
                .isInstanceOf(DecodeResult.Accepted.class);
        assertThat(reason(receiver.decode(sender.encode(MessageKind.DSM_UPDATE, 36, new byte[0]))))
                .isEqualTo(RejectReason.REPLAYED);
        assertThat(receiver.decode(sender.encode(MessageKind.DSM_UPDATE, 37, new byte[0])))
                .isInstanceOf(DecodeResult.Accepted.class);
    }

    @Test
    void replayWindowsAreKeptPerSender() {
        FrameCodec receiver = new FrameCodec(GROUP, KEY, 9);
        byte[] fromOne = new FrameCodec(GROUP, KEY, 1).encode(MessageKind.DSM_UPDATE, 7, new byte[0]);
        byte[] fromTwo = new FrameCodec(GROUP, KEY, 2).encode(MessageKind.DSM_UPDATE, 7, new byte[0]);
        assertThat(receiver.decode(fromOne)).isInstanceOf(DecodeResult.Accepted.class);
        assertThat(receiver.decode(fromTwo)).isInstanceOf(DecodeResult.Accepted.class);
    }

    @Test
    void decodeReadsOnlyTheGivenLength() {
        FrameCodec sender = new FrameCodec(GROUP, KEY, 1);
        byte[] good = sender.encode(MessageKind.DSM_UPDATE, 5, new byte[] {1, 2});
        byte[] padded = Arrays.copyOf(good, good.length + 100);
        Arrays.fill(padded, good.length, padded.length, (byte) 0x5A);
        assertThat(frame(new FrameCodec(GROUP, KEY, 2).decode(padded, good.length)).payload()).containsExactly(1, 2);
        assertThatThrownBy(() -> new FrameCodec(GROUP, KEY, 2).decode(good, good.length + 1))
                .isInstanceOf(IllegalArgumentException.class);
    }

    @Test
    void participantIdsMustFitSixteenBits() {
        assertThatThrownBy(() -> new FrameCodec(GROUP, KEY, 65_536)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> new FrameCodec(GROUP, KEY, -1)).isInstanceOf(IllegalArgumentException.class);
        byte[] datagram = new FrameCodec(GROUP, KEY, 65_535).encode(MessageKind.DSM_UPDATE, 1, new byte[0]);
        assertThat(frame(new FrameCodec(GROUP, KEY, 0).decode(datagram)).senderId()).isEqualTo(65_535);
    }

    @Test
    void framesCompareByContentAndPrintNoPayloadBytes() {
        Frame a = new Frame(MessageKind.DSM_UPDATE, 1, 2, -1L, new byte[] {1, 2});
        Frame b = new Frame(MessageKind.DSM_UPDATE, 1, 2, -1L, new byte[] {1, 2});
        assertThat(a).isEqualTo(b).hasSameHashCodeAs(b);
        assertThat(a).isNotEqualTo(new Frame(MessageKind.DSM_UPDATE, 1, 2, -1L, new byte[] {1, 3}));
        assertThat(a.toString()).contains("sequence=18446744073709551615").contains("2 bytes");
    }
}
