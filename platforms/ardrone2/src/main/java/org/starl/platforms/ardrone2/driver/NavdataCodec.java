package org.starl.platforms.ardrone2.driver;

import java.nio.Buffer;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.util.EnumMap;
import java.util.Map;

/**
 * Navdata packets, little-endian: uint32 header {@code 0x55667788}, uint32 state, uint32
 * sequence, uint32 vision flag, then options {uint16 tag, uint16 size (header included),
 * data}, ending with the checksum option (tag {@code 0xFFFF}, size 8: the uint32 sum of all
 * the bytes before it).
 *
 * <p>{@link #decode} never throws: a short, corrupt or malformed packet gives a
 * {@link Rejected} result naming the problem, and is counted. Unknown options are skipped.
 * One codec per connection (the counters are not thread-safe).
 */
public final class NavdataCodec {
    /** The checksum option's tag. */
    public static final int CHECKSUM_TAG = 0xFFFF;
    /** The checksum option's size. */
    public static final int CHECKSUM_SIZE = 8;
    static final int HEADER_BYTES = 16;
    /** The demo fields the codec reads end here (offset from the option's start). */
    static final int DEMO_FIELDS_END = 40;

    /** Why a packet was rejected. */
    public enum Problem {
        /** Shorter than the 16-byte header plus a checksum option. */
        TOO_SHORT,
        /** The first word is not 0x55667788. */
        BAD_HEADER,
        /** An option's size is under 4 or runs past the end of the packet. */
        BAD_OPTION_SIZE,
        /** The demo option is too short for its fields. */
        BAD_DEMO_SIZE,
        /** The checksum option is missing or not 8 bytes. */
        NO_CHECKSUM,
        /** The checksum does not match the bytes. */
        BAD_CHECKSUM
    }

    /** What {@link #decode} made of a packet. */
    public sealed interface Result permits Decoded, Rejected {
    }

    /** A packet that decoded. */
    public record Decoded(Navdata navdata) implements Result {
    }

    /** A packet that did not. */
    public record Rejected(Problem problem) implements Result {
    }

    private final Map<Problem, Integer> rejected = new EnumMap<>(Problem.class);
    private long decoded;

    /** Decodes the first {@code length} bytes of {@code data}. */
    public Result decode(byte[] data, int length) {
        Result result = decodeUncounted(data, length);
        if (result instanceof Rejected rejection) {
            rejected.merge(rejection.problem(), 1, Integer::sum);
        } else {
            decoded++;
        }
        return result;
    }

    /** Packets decoded so far. */
    public long decodedCount() {
        return decoded;
    }

    /** Packets rejected so far for {@code problem}. */
    public int rejectedCount(Problem problem) {
        return rejected.getOrDefault(problem, 0);
    }

    /** Packets rejected so far, for any reason. */
    public int rejectedCount() {
        int total = 0;
        for (int count : rejected.values()) {
            total += count;
        }
        return total;
    }

    private static Result decodeUncounted(byte[] data, int length) {
        if (data == null || length < HEADER_BYTES + CHECKSUM_SIZE || length > data.length) {
            return new Rejected(Problem.TOO_SHORT);
        }
        ByteBuffer in = ByteBuffer.wrap(data, 0, length).order(ByteOrder.LITTLE_ENDIAN);
        if (in.getInt(0) != Navdata.HEADER) {
            return new Rejected(Problem.BAD_HEADER);
        }
        int state = in.getInt(4);
        long sequence = in.getInt(8) & 0xFFFFFFFFL;
        int vision = in.getInt(12);
        NavdataDemo demo = null;
        int offset = HEADER_BYTES;
        while (offset + 4 <= length) {
            int tag = in.getShort(offset) & 0xFFFF;
            int size = in.getShort(offset + 2) & 0xFFFF;
            if (size < 4 || offset + size > length) {
                return new Rejected(Problem.BAD_OPTION_SIZE);
            }
            if (tag == CHECKSUM_TAG) {
                if (size != CHECKSUM_SIZE) {
                    return new Rejected(Problem.NO_CHECKSUM);
                }
                long expected = in.getInt(offset + 4) & 0xFFFFFFFFL;
                if (expected != checksum(data, offset)) {
                    return new Rejected(Problem.BAD_CHECKSUM);
                }
                return new Decoded(new Navdata(state, sequence, vision, demo));
            }
            if (tag == NavdataDemo.TAG) {
                if (size < DEMO_FIELDS_END) {
                    return new Rejected(Problem.BAD_DEMO_SIZE);
                }
                demo = new NavdataDemo(in.getInt(offset + 4), in.getInt(offset + 8), in.getFloat(offset + 12),
                        in.getFloat(offset + 16), in.getFloat(offset + 20), in.getInt(offset + 24),
                        in.getFloat(offset + 28), in.getFloat(offset + 32), in.getFloat(offset + 36));
            }
            offset += size;
        }
        return new Rejected(Problem.NO_CHECKSUM);
    }

    /** The uint32 sum of the first {@code length} bytes of {@code data}, each unsigned. */
    static long checksum(byte[] data, int length) {
        long sum = 0;
        for (int i = 0; i < length; i++) {
            sum += data[i] & 0xFF;
        }
        return sum & 0xFFFFFFFFL;
    }

    /** The packet for {@code navdata}, with the demo option if it has one, and the checksum. */
    public static byte[] encode(Navdata navdata) {
        int length = HEADER_BYTES + (navdata.demo() != null ? NavdataDemo.SIZE : 0) + CHECKSUM_SIZE;
        ByteBuffer out = ByteBuffer.allocate(length).order(ByteOrder.LITTLE_ENDIAN);
        out.putInt(Navdata.HEADER).putInt(navdata.state()).putInt((int) navdata.sequence()).putInt(navdata.visionFlag());
        NavdataDemo demo = navdata.demo();
        if (demo != null) {
            int start = out.position();
            out.putShort((short) NavdataDemo.TAG).putShort((short) NavdataDemo.SIZE);
            out.putInt(demo.controlState()).putInt(demo.batteryPercent()).putFloat(demo.pitchMilliDeg())
                    .putFloat(demo.rollMilliDeg()).putFloat(demo.yawMilliDeg()).putInt(demo.altitudeMm())
                    .putFloat(demo.vxMmPerS()).putFloat(demo.vyMmPerS()).putFloat(demo.vzMmPerS());
            // Through Buffer: ByteBuffer.position(int) returning ByteBuffer is Java 9+, not on Android.
            ((Buffer) out).position(start + NavdataDemo.SIZE);
        }
        int checksumAt = out.position();
        byte[] bytes = out.array();
        long sum = checksum(bytes, checksumAt);
        out.putShort((short) CHECKSUM_TAG).putShort((short) CHECKSUM_SIZE).putInt((int) sum);
        return bytes;
    }
}
