package org.starl.runtime.dsm;

import java.util.ArrayList;
import java.util.List;
import org.starl.runtime.codec.ByteReader;
import org.starl.runtime.codec.ByteWriter;
import org.starl.runtime.codec.MalformedPayloadException;

/**
 * The two shared-memory messages and their payload encoding.
 *
 * <pre>
 * update := count:varint entry*
 * entry  := name owner:zigzag major:varint writer:zigzag value
 * digest := flags:byte from:key [to:key] count:varint (name owner:zigzag major:varint writer:zigzag)*
 * key    := name:string slot:zigzag
 * name   := string, where the empty string means "the same name as the entry before"
 * </pre>
 * summary := flags:byte(4) count:varint hash:8 bytes
 * </pre>
 * A summary says how many slots its sender holds writes for and the XOR of a 64-bit hash of
 * each such slot's (name, slot, stamp): equal summaries mean equal replicas (but for a
 * 2<sup>-64</sup> chance), so replicas in agreement exchange nothing else.
 * <pre>
 * </pre>
 * A digest covers the slots from {@code from} to {@code to}, both inclusive, and lists the
 * stamps of those its sender holds other than initial values. Flags: bit 0 asks the receiver
 * to answer with its own digest of the same range when it sees the sender holds something
 * newer; bit 1 says the range runs to the last slot of all, and then {@code to} is absent.
 */
final class DsmMessages {
    private static final int FLAG_ECHO = 1;
    private static final int FLAG_TO_END = 2;
    private static final int FLAG_SUMMARY = 4;
    /** An entry or version takes at least 4 bytes, which bounds counts by what remains. */
    private static final int MIN_ENTRY_BYTES = 4;

    private DsmMessages() {
    }

    /** One slot's value with its stamp. */
    record Entry(SlotKey key, Stamp stamp, Object value) {
    }

    /** One slot's stamp, as a digest lists it. */
    record Version(SlotKey key, Stamp stamp) {
    }

    /** The non-initial stamps the sender holds for the slots from {@code from} to {@code to} (null: to the end). */
    record Digest(boolean echo, SlotKey from, SlotKey to, List<Version> versions) {

        /** True if {@code key} lies in the range this digest covers. */
        boolean covers(SlotKey key) {
            return key.compareTo(from) >= 0 && (to == null || key.compareTo(to) <= 0);
        }
    }

    /** Writes an update's header for {@code count} entries. */
    static void writeUpdateHeader(ByteWriter out, int count) {
        out.writeVarLong(count);
    }

    /** Appends one entry; {@code previousName} is the name of the entry before, or null. */
    static void writeEntry(ByteWriter out, Entry entry, String previousName) {
        writeVersion(out, entry.key().name(), entry.key().slot(), entry.stamp(), previousName);
        ValueCodec.write(out, entry.value());
    }

    static List<Entry> readUpdate(byte[] payload) {
        ByteReader in = new ByteReader(payload);
        int count = in.readCount(in.remaining() / MIN_ENTRY_BYTES, "entry count");
        List<Entry> entries = new ArrayList<>(count);
        String previousName = null;
        for (int i = 0; i < count; i++) {
            SlotKey key = readKey(in, previousName);
            Stamp stamp = readStamp(in);
            entries.add(new Entry(key, stamp, ValueCodec.read(in)));
            previousName = key.name();
        }
        in.expectEnd();
        return entries;
    }

    /** A replica's summary: the number of slots holding writes and the XOR of their hashes. */
    record Summary(long count, long hash) {
    }

    static byte[] writeSummary(Summary summary) {
        ByteWriter out = new ByteWriter(16);
        out.writeByte(FLAG_SUMMARY).writeVarLong(summary.count());
        out.writeLong(summary.hash());
        return out.toByteArray();
    }

    /** True if a digest payload is a summary (checked before reading it as either). */
    static boolean isSummary(byte[] payload) {
        return payload.length > 0 && payload[0] == FLAG_SUMMARY;
    }

    static Summary readSummary(byte[] payload) {
        ByteReader in = new ByteReader(payload);
        in.readByte();
        long count = in.readVarLong();
        long hash = in.readLong();
        in.expectEnd();
        return new Summary(count, hash);
    }

    static void writeDigestHeader(ByteWriter out, boolean echo, SlotKey from, SlotKey to, int count) {
        out.writeByte((echo ? FLAG_ECHO : 0) | (to == null ? FLAG_TO_END : 0));
        out.writeString(from.name()).writeZigZag(from.slot());
        if (to != null) {
            out.writeString(to.name()).writeZigZag(to.slot());
        }
        out.writeVarLong(count);
    }

    static void writeVersion(ByteWriter out, Version version, String previousName) {
        writeVersion(out, version.key().name(), version.key().slot(), version.stamp(), previousName);
    }

    /** Appends the version of slot ({@code name}, {@code slot}): a digest of a replica lists hundreds, with no key made for each. */
    static void writeVersion(ByteWriter out, String name, int slot, Stamp stamp, String previousName) {
        out.writeString(name.equals(previousName) ? "" : name);
        out.writeZigZag(slot);
        out.writeVarLong(stamp.major());
        out.writeZigZag(stamp.writer());
    }

    static Digest readDigest(byte[] payload) {
        ByteReader in = new ByteReader(payload);
        int flags = in.readByte();
        if ((flags & ~(FLAG_ECHO | FLAG_TO_END)) != 0) {
            throw new MalformedPayloadException("unknown digest flags " + flags);
        }
        SlotKey from = new SlotKey(in.readString(), readSlot(in));
        SlotKey to = (flags & FLAG_TO_END) != 0 ? null : new SlotKey(in.readString(), readSlot(in));
        if (to != null && to.compareTo(from) < 0) {
            throw new MalformedPayloadException("digest range ends before it starts");
        }
        int count = in.readCount(in.remaining() / MIN_ENTRY_BYTES, "version count");
        List<Version> versions = new ArrayList<>(count);
        String previousName = null;
        for (int i = 0; i < count; i++) {
            SlotKey key = readKey(in, previousName);
            versions.add(new Version(key, readStamp(in)));
            previousName = key.name();
        }
        in.expectEnd();
        return new Digest((flags & FLAG_ECHO) != 0, from, to, versions);
    }

    private static SlotKey readKey(ByteReader in, String previousName) {
        String name = in.readString();
        if (name.isEmpty()) {
            if (previousName == null) {
                throw new MalformedPayloadException("first entry refers to a previous name");
            }
            name = previousName;
        }
        return new SlotKey(name, readSlot(in));
    }

    private static int readSlot(ByteReader in) {
        long slot = in.readZigZag();
        if (slot < SlotKey.MULTI_WRITER || slot > 0xFFFF) {
            throw new MalformedPayloadException("slot " + slot + " is out of range");
        }
        return (int) slot;
    }

    private static Stamp readStamp(ByteReader in) {
        long major = in.readVarLong();
        long writer = in.readZigZag();
        if (major < 0 || writer < -1 || writer > 0xFFFF) {
            throw new MalformedPayloadException("stamp (" + major + ", " + writer + ") is out of range");
        }
        return new Stamp(major, (int) writer);
    }
}
