package org.starl.runtime.coord;

import java.util.ArrayList;
import java.util.List;
import org.starl.runtime.codec.ByteReader;
import org.starl.runtime.codec.ByteWriter;
import org.starl.runtime.codec.MalformedPayloadException;
import org.starl.runtime.dsm.WriteSet;

/** Payloads of the lock protocol. Decoders throw only {@link MalformedPayloadException}. */
final class LockMessages {
    static final int MAX_LOCK_NAME_CHARS = 200;
    private static final int MAX_UPDATES = 64;

    private LockMessages() {
    }

    /** A request for {@code lock}, sent at {@code sentMicros} on the requester's clock. */
    record Request(String lock, long sentMicros) {
    }

    /** A grant of {@code lock} under {@code token}, answering the request sent at {@code echoMicros}. */
    record Grant(String lock, long token, long echoMicros, WriteSet writes) {
    }

    /** The release of {@code lock} held under {@code token}, with the shared writes made under it. */
    record Release(String lock, long token, WriteSet writes) {
    }

    static byte[] request(Request request) {
        return new ByteWriter(32).writeString(request.lock()).writeZigZag(request.sentMicros()).toByteArray();
    }

    static Request readRequest(byte[] payload) {
        ByteReader in = new ByteReader(payload);
        Request request = new Request(readLock(in), readTime(in));
        in.expectEnd();
        return request;
    }

    static byte[] grant(Grant grant) {
        ByteWriter out = new ByteWriter(64).writeString(grant.lock()).writeVarLong(grant.token())
                .writeZigZag(grant.echoMicros());
        writeUpdates(out, grant.writes());
        return out.toByteArray();
    }

    static Grant readGrant(byte[] payload) {
        ByteReader in = new ByteReader(payload);
        Grant grant = new Grant(readLock(in), in.readVarLong(), readTime(in), readUpdates(in));
        in.expectEnd();
        return grant;
    }

    static byte[] release(Release release) {
        ByteWriter out = new ByteWriter(64).writeString(release.lock()).writeVarLong(release.token());
        writeUpdates(out, release.writes());
        return out.toByteArray();
    }

    static Release readRelease(byte[] payload) {
        ByteReader in = new ByteReader(payload);
        Release release = new Release(readLock(in), in.readVarLong(), readUpdates(in));
        in.expectEnd();
        return release;
    }

    /** Bytes {@link #writeUpdates} adds for {@code update}, at most. */
    static int encodedSize(byte[] update) {
        return update.length + 5;
    }

    private static void writeUpdates(ByteWriter out, WriteSet writes) {
        out.writeVarLong(writes.payloads().size());
        for (byte[] update : writes.payloads()) {
            out.writeVarLong(update.length);
            out.writeBytes(update);
        }
    }

    private static WriteSet readUpdates(ByteReader in) {
        int count = in.readCount(MAX_UPDATES, "lock updates");
        List<byte[]> updates = new ArrayList<>(count);
        for (int i = 0; i < count; i++) {
            int length = in.readCount(in.remaining(), "update bytes");
            byte[] update = new byte[length];
            for (int b = 0; b < length; b++) {
                update[b] = (byte) in.readByte();
            }
            updates.add(update);
        }
        return WriteSet.of(updates);
    }

    private static String readLock(ByteReader in) {
        String lock = in.readString();
        if (lock.isEmpty() || lock.length() > MAX_LOCK_NAME_CHARS) {
            throw new MalformedPayloadException("bad lock name length " + lock.length());
        }
        return lock;
    }

    private static long readTime(ByteReader in) {
        return in.readZigZag();
    }
}
