package org.starl.runtime.net;

import java.util.Arrays;
import java.util.Objects;

/**
 * One decoded message: the header fields of the wire format and the payload.
 *
 * @param kind      what the payload is
 * @param groupId   the robot group it belongs to
 * @param senderId  the participant that sent it, 0..65535
 * @param sequence  the sender's sequence number, {@code (bootEpoch << 32) | counter}, unsigned
 * @param payload   the payload bytes; the frame owns the array, do not modify it
 */
public record Frame(MessageKind kind, int groupId, int senderId, long sequence, byte[] payload) {

    /** Checks the fields. */
    public Frame {
        Objects.requireNonNull(kind, "kind");
        Objects.requireNonNull(payload, "payload");
        if (senderId < 0 || senderId > FrameCodec.MAX_PARTICIPANT_ID) {
            throw new IllegalArgumentException("senderId must be in 0.." + FrameCodec.MAX_PARTICIPANT_ID + ", was " + senderId);
        }
    }

    // A record compares arrays by identity; two frames with equal bytes are the same frame.
    @Override
    public boolean equals(Object other) {
        return other instanceof Frame that
                && kind == that.kind
                && groupId == that.groupId
                && senderId == that.senderId
                && sequence == that.sequence
                && Arrays.equals(payload, that.payload);
    }

    @Override
    public int hashCode() {
        return Objects.hash(kind, groupId, senderId, sequence) * 31 + Arrays.hashCode(payload);
    }

    @Override
    public String toString() {
        return "Frame[kind=" + kind + ", groupId=" + groupId + ", senderId=" + senderId
                + ", sequence=" + Long.toUnsignedString(sequence) + ", payload=" + payload.length + " bytes]";
    }
}
