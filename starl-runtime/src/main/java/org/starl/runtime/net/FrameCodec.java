package org.starl.runtime.net;

import java.nio.ByteBuffer;
import java.security.InvalidKeyException;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.Objects;
import javax.crypto.Mac;
import javax.crypto.ShortBufferException;
import org.starl.runtime.util.IdTable;

/**
 * The wire format of StarL messages: encodes frames and authenticates, checks and decodes
 * received datagrams. Layout, big-endian:
 *
 * <pre>
 * offset  size  field
 *      0     2  magic 0x53 0x4C ("SL")
 *      2     1  version (1)
 *      3     1  message kind code ({@link MessageKind#code()})
 *      4     4  group id
 *      8     2  sender id, unsigned
 *     10     8  sequence number
 *     18     2  payload length n, unsigned
 *     20     n  payload
 *   20+n    16  tag: the first 16 bytes of HMAC-SHA256(group key, bytes 0 .. 20+n-1)
 * </pre>
 *
 * <p>Decoding never throws on any content: it returns {@link DecodeResult.Rejected} with a
 * {@link RejectReason}. The cheap structural checks come first, then the tag, then the replay
 * check; only a frame whose tag verified can advance a sender's {@link ReplayWindow}, so
 * forged frames cannot make authentic ones look replayed.
 *
 * <p>A codec keeps one {@link Mac} and the replay windows of all senders: it is not
 * thread-safe and belongs to one robot, used only on that robot's clock.
 */
public final class FrameCodec {
    /** Largest datagram sent or accepted: fits a 1500-byte Ethernet MTU with IP, UDP and tunnel headers. */
    public static final int MAX_DATAGRAM_BYTES = 1400;
    /** Bytes before the payload. */
    public static final int HEADER_BYTES = 20;
    /** Bytes of the truncated HMAC tag after the payload. */
    public static final int TAG_BYTES = 16;
    /** Header and tag: a frame is its payload plus this. */
    public static final int OVERHEAD_BYTES = HEADER_BYTES + TAG_BYTES;
    /** Largest payload: {@value #MAX_DATAGRAM_BYTES} - {@value #OVERHEAD_BYTES}. */
    public static final int MAX_PAYLOAD_BYTES = MAX_DATAGRAM_BYTES - OVERHEAD_BYTES;
    /** The wire-format version this codec writes and reads. */
    public static final int VERSION = 1;
    /** Participant ids are carried in 16 bits. */
    public static final int MAX_PARTICIPANT_ID = 0xFFFF;

    static final byte MAGIC_0 = 0x53;
    static final byte MAGIC_1 = 0x4C;
    private static final String HMAC = "HmacSHA256";
    private static final int OFFSET_KIND = 3;
    private static final int OFFSET_GROUP = 4;
    private static final int OFFSET_SENDER = 8;
    private static final int OFFSET_SEQUENCE = 10;
    private static final int OFFSET_LENGTH = 18;

    private final int groupId;
    private final int selfId;
    private final Mac mac;
    /**
     * Replay windows by sender id, one for each sender heard: in a large group a robot hears
     * only those in radio range, so the table is sized by them, not by the ids (0..65535).
     */
    private final IdTable<ReplayWindow> windows = new IdTable<>(MAX_PARTICIPANT_ID + 1);
    // Scratch for tag checks, reused so that rejecting a flood of forgeries allocates nothing.
    private final byte[] fullMac = new byte[32];
    private final byte[] expectedTag = new byte[TAG_BYTES];
    private final byte[] receivedTag = new byte[TAG_BYTES];
    /** Tags verified by this codec or its siblings under the same key, or null. */
    private final TagMemo verifiedTags;

    /**
     * A codec for robot {@code selfId} of group {@code groupId}.
     *
     * @param groupId which group's frames to accept; frames of other groups are {@link RejectReason#WRONG_GROUP}
     * @param key     the group's shared secret
     * @param selfId  this robot's participant id, 0..65535: written as sender, and its own frames are {@link RejectReason#FROM_SELF}
     */
    public FrameCodec(int groupId, GroupKey key, int selfId) {
        this(groupId, key, selfId, null);
    }

    /**
     * A codec that shares the tags it computes and verifies with the other codecs of
     * {@code verifiedTags} (the simulator's robots), so that a datagram one of them sends is
     * not checked again by the many it is delivered to.
     *
     * @throws IllegalArgumentException if the memo is for another key
     */
    public FrameCodec(int groupId, GroupKey key, int selfId, TagMemo verifiedTags) {
        Objects.requireNonNull(key, "key");
        if (verifiedTags != null && verifiedTags.key() != key) {
            throw new IllegalArgumentException("the tag memo belongs to another key");
        }
        this.verifiedTags = verifiedTags;
        if (selfId < 0 || selfId > MAX_PARTICIPANT_ID) {
            throw new IllegalArgumentException("selfId must be in 0.." + MAX_PARTICIPANT_ID + ", was " + selfId);
        }
        this.groupId = groupId;
        this.selfId = selfId;
        try {
            this.mac = Mac.getInstance(HMAC);
            mac.init(key.hmacKey(HMAC));
        } catch (NoSuchAlgorithmException | InvalidKeyException e) {
            // Every Java platform and Android must provide HmacSHA256, and any non-empty key suits it.
            throw new IllegalStateException("HmacSHA256 is not available", e);
        }
    }

    /** The group whose frames this codec writes and accepts. */
    public int groupId() {
        return groupId;
    }

    /** The participant id written as sender. */
    public int selfId() {
        return selfId;
    }

    /**
     * The frame carrying {@code payload} from this robot.
     *
     * @param sequence a number this robot has never used before (see {@link Messenger})
     * @throws IllegalArgumentException if the payload exceeds {@link #MAX_PAYLOAD_BYTES}
     */
    public byte[] encode(MessageKind kind, long sequence, byte[] payload) {
        Objects.requireNonNull(kind, "kind");
        Objects.requireNonNull(payload, "payload");
        if (payload.length > MAX_PAYLOAD_BYTES) {
            throw new IllegalArgumentException(
                    "payload of " + payload.length + " bytes exceeds the maximum of " + MAX_PAYLOAD_BYTES);
        }
        byte[] frame = new byte[OVERHEAD_BYTES + payload.length];
        ByteBuffer.wrap(frame)
                .put(MAGIC_0).put(MAGIC_1)
                .put((byte) VERSION)
                .put((byte) kind.code())
                .putInt(groupId)
                .putShort((short) selfId)
                .putLong(sequence)
                .putShort((short) payload.length)
                .put(payload);
        computeTag(frame, HEADER_BYTES + payload.length);
        System.arraycopy(expectedTag, 0, frame, HEADER_BYTES + payload.length, TAG_BYTES);
        if (verifiedTags != null) {
            // Its recipients need not compute the tag again (the caller may change the frame: a copy).
            verifiedTags.remember(frame.clone(), frame.length);
        }
        return frame;
    }

    /** Decodes a whole datagram; see {@link #decode(byte[], int)}. */
    public DecodeResult decode(byte[] datagram) {
        return decode(datagram, datagram == null ? 0 : datagram.length);
    }

    /**
     * Checks and decodes the first {@code length} bytes of {@code datagram}. Never throws for
     * any content; a null datagram is {@link RejectReason#TRUNCATED}.
     *
     * @throws IllegalArgumentException if {@code length} is negative or beyond the array: a caller's bug, not the network's
     */
    public DecodeResult decode(byte[] datagram, int length) {
        if (datagram != null && (length < 0 || length > datagram.length)) {
            throw new IllegalArgumentException("length " + length + " outside the array of " + datagram.length);
        }
        if (datagram == null || length < OVERHEAD_BYTES) {
            return reject(RejectReason.TRUNCATED);
        }
        RejectReason structural = checkStructure(datagram, length);
        if (structural != null) {
            return reject(structural);
        }
        int payloadLength = length - OVERHEAD_BYTES;
        if (verifiedTags == null || !verifiedTags.verified(datagram, length)) {
            computeTag(datagram, HEADER_BYTES + payloadLength);
            System.arraycopy(datagram, HEADER_BYTES + payloadLength, receivedTag, 0, TAG_BYTES);
            if (!MessageDigest.isEqual(expectedTag, receivedTag)) {
                return reject(RejectReason.BAD_TAG);
            }
            if (verifiedTags != null) {
                verifiedTags.remember(datagram, length);
            }
        }
        ByteBuffer header = ByteBuffer.wrap(datagram, 0, HEADER_BYTES);
        int senderId = header.getShort(OFFSET_SENDER) & 0xFFFF;
        long sequence = header.getLong(OFFSET_SEQUENCE);
        if (!windowOf(senderId).accept(sequence)) {
            return reject(RejectReason.REPLAYED);
        }
        byte[] payload = new byte[payloadLength];
        System.arraycopy(datagram, HEADER_BYTES, payload, 0, payloadLength);
        MessageKind kind = MessageKind.fromCode(datagram[OFFSET_KIND] & 0xFF);
        return new DecodeResult.Accepted(new Frame(kind, groupId, senderId, sequence, payload));
    }

    /** The first structural fault of a datagram of at least {@link #OVERHEAD_BYTES}, or null. */
    private RejectReason checkStructure(byte[] datagram, int length) {
        ByteBuffer header = ByteBuffer.wrap(datagram, 0, HEADER_BYTES);
        if (datagram[0] != MAGIC_0 || datagram[1] != MAGIC_1) {
            return RejectReason.BAD_MAGIC;
        }
        if ((datagram[2] & 0xFF) != VERSION) {
            return RejectReason.UNSUPPORTED_VERSION;
        }
        int declaredLength = header.getShort(OFFSET_LENGTH) & 0xFFFF;
        if (declaredLength > MAX_PAYLOAD_BYTES) {
            return RejectReason.BAD_LENGTH;
        }
        int actualLength = length - OVERHEAD_BYTES;
        if (declaredLength > actualLength) {
            return RejectReason.TRUNCATED;
        }
        if (declaredLength < actualLength) {
            return RejectReason.BAD_LENGTH;
        }
        if (header.getInt(OFFSET_GROUP) != groupId) {
            return RejectReason.WRONG_GROUP;
        }
        if (MessageKind.fromCode(datagram[OFFSET_KIND] & 0xFF) == null) {
            return RejectReason.UNKNOWN_KIND;
        }
        if ((header.getShort(OFFSET_SENDER) & 0xFFFF) == selfId) {
            return RejectReason.FROM_SELF;
        }
        return null;
    }

    /** Leaves the tag of {@code data[0 .. length)} in {@link #expectedTag}. */
    private void computeTag(byte[] data, int length) {
        mac.update(data, 0, length);
        try {
            mac.doFinal(fullMac, 0);
        } catch (ShortBufferException e) {
            throw new IllegalStateException("HMAC-SHA256 output is 32 bytes", e);
        }
        System.arraycopy(fullMac, 0, expectedTag, 0, TAG_BYTES);
    }

    private static DecodeResult reject(RejectReason reason) {
        return DecodeResult.Rejected.of(reason);
    }

    private ReplayWindow windowOf(int senderId) {
        ReplayWindow window = windows.get(senderId);
        if (window == null) {
            window = new ReplayWindow();
            windows.put(senderId, window);
        }
        return window;
    }

    /** How many senders this codec keeps a replay window for: those it accepted a frame from. */
    int sendersKnown() {
        return windows.size();
    }
}
