package org.starl.platforms.irobotcreate.driver;

import java.util.List;
import org.starl.platforms.irobotcreate.control.CreateKinematics;

/**
 * The commands of the iRobot Open Interface as bytes (docs/platforms.md): opcodes, Drive's
 * special radii, 16-bit values big-endian in two's complement, arguments clamped to the
 * Create's limits. Pure functions; {@link CreateMotionDriver} and {@link CreateSensorReader}
 * write what they return.
 */
public final class OpenInterface {
    private OpenInterface() {
    }

    /** Opcode: start the Open Interface (passive mode). */
    public static final int START = 128;
    /** Opcode: set the baud rate, one argument. */
    public static final int BAUD = 129;
    /** Opcode: safe mode. */
    public static final int SAFE = 131;
    /** Opcode: full mode. */
    public static final int FULL = 132;
    /** Opcode: reset (the robot reboots into off mode). */
    public static final int RESET = 7;
    /** Opcode: stop the Open Interface (Create 2): off mode. */
    public static final int STOP = 173;
    /** Opcode: Drive, velocity and radius. */
    public static final int DRIVE = 137;
    /** Opcode: Drive Direct, right and left wheel velocities. */
    public static final int DRIVE_DIRECT = 145;
    /** Opcode: Sensors, one packet id; the reply is its data bytes. */
    public static final int SENSORS = 142;
    /** Opcode: Query List, a count and packet ids; the reply is their data bytes in order. */
    public static final int QUERY_LIST = 149;
    /** Opcode: Stream, a count and packet ids; a frame follows every 15 ms. */
    public static final int STREAM = 148;
    /** Opcode: Pause/Resume Stream, 0 pauses and 1 resumes. */
    public static final int PAUSE_RESUME_STREAM = 150;
    /** The first byte of every stream frame. */
    public static final int STREAM_HEADER = 19;
    /** Microseconds between stream frames. */
    public static final long STREAM_PERIOD_MICROS = 15_000;

    /** Drive radius meaning "straight" (0x8000; 0x7FFF means the same). */
    public static final int RADIUS_STRAIGHT = 0x8000;
    /** Drive radius meaning "straight", the other spelling. */
    public static final int RADIUS_STRAIGHT_ALT = 0x7FFF;
    /** Drive radius meaning "turn in place clockwise" (0xFFFF). */
    public static final int RADIUS_CLOCKWISE = -1;
    /** Drive radius meaning "turn in place counter-clockwise" (0x0001). */
    public static final int RADIUS_COUNTER_CLOCKWISE = 1;

    private static final int MAX_SPEED = (int) CreateKinematics.MAX_WHEEL_SPEED_MM_PER_S;
    private static final int MAX_RADIUS = (int) CreateKinematics.MAX_RADIUS_MM;

    /** {@code [128]} */
    public static byte[] start() {
        return bytes(START);
    }

    /** {@code [131]} */
    public static byte[] safe() {
        return bytes(SAFE);
    }

    /** {@code [132]} */
    public static byte[] full() {
        return bytes(FULL);
    }

    /** {@code [7]} */
    public static byte[] reset() {
        return bytes(RESET);
    }

    /** {@code [173]} (Create 2) */
    public static byte[] stop() {
        return bytes(STOP);
    }

    /**
     * {@code [137][vHi][vLo][rHi][rLo]}. The velocity is clamped to ±500 mm/s; the radius is
     * passed as is if it is one of the special values ({@link #RADIUS_STRAIGHT} (also given as
     * -32768), {@link #RADIUS_STRAIGHT_ALT}, {@link #RADIUS_CLOCKWISE},
     * {@link #RADIUS_COUNTER_CLOCKWISE}), and clamped to ±2000 mm otherwise.
     */
    public static byte[] drive(int velocityMmPerS, int radiusMm) {
        int radius = isSpecialRadius(radiusMm) ? radiusMm : clamp(radiusMm, MAX_RADIUS);
        return withTwoInt16(DRIVE, clamp(velocityMmPerS, MAX_SPEED), radius);
    }

    /** Drive straight at {@code velocityMmPerS}: {@code [137][v][128 0]}. */
    public static byte[] driveStraight(int velocityMmPerS) {
        return drive(velocityMmPerS, RADIUS_STRAIGHT);
    }

    /**
     * Turn in place, both wheels at {@code wheelSpeedMmPerS} (clamped to 0..500) in opposite
     * directions: radius {@code 0x0001} counter-clockwise, {@code 0xFFFF} clockwise.
     */
    public static byte[] driveTurnInPlace(int wheelSpeedMmPerS, boolean counterClockwise) {
        return drive(Math.max(0, wheelSpeedMmPerS), counterClockwise ? RADIUS_COUNTER_CLOCKWISE : RADIUS_CLOCKWISE);
    }

    /** {@code [145][rightHi][rightLo][leftHi][leftLo]}, each clamped to ±500 mm/s. */
    public static byte[] driveDirect(int rightMmPerS, int leftMmPerS) {
        return withTwoInt16(DRIVE_DIRECT, clamp(rightMmPerS, MAX_SPEED), clamp(leftMmPerS, MAX_SPEED));
    }

    /** {@code [142][id]} */
    public static byte[] sensors(SensorPacket packet) {
        return bytes(SENSORS, packet.id());
    }

    /** {@code [149][n][ids...]} */
    public static byte[] queryList(List<SensorPacket> packets) {
        return withIds(QUERY_LIST, packets);
    }

    /** {@code [148][n][ids...]}; an empty list stops the stream. */
    public static byte[] stream(List<SensorPacket> packets) {
        return withIds(STREAM, packets);
    }

    /** {@code [150][1]} to resume the stream, {@code [150][0]} to pause it. */
    public static byte[] pauseResumeStream(boolean resume) {
        return bytes(PAUSE_RESUME_STREAM, resume ? 1 : 0);
    }

    /** True if {@code radiusMm} is one of Drive's special values rather than a radius. */
    public static boolean isSpecialRadius(int radiusMm) {
        return radiusMm == RADIUS_STRAIGHT || radiusMm == -RADIUS_STRAIGHT || radiusMm == RADIUS_STRAIGHT_ALT
                || radiusMm == RADIUS_CLOCKWISE || radiusMm == RADIUS_COUNTER_CLOCKWISE;
    }

    /** The number of data bytes in the reply to a Sensors or Query List request for {@code packets}. */
    public static int replySize(List<SensorPacket> packets) {
        int size = 0;
        for (SensorPacket packet : packets) {
            size += packet.size();
        }
        return size;
    }

    /** The stream frame {@code [19][N][id][data]...[checksum]} carrying {@code frame}'s packets in order. */
    public static byte[] streamFrame(SensorFrame frame) {
        List<SensorPacket> packets = frame.packets();
        int n = packets.size() + replySize(packets);
        if (n > 255) {
            throw new IllegalArgumentException("a stream frame carries at most 255 bytes, not " + n);
        }
        byte[] out = new byte[n + 3];
        out[0] = (byte) STREAM_HEADER;
        out[1] = (byte) n;
        int at = 2;
        for (SensorPacket packet : packets) {
            out[at] = (byte) packet.id();
            packet.encode(frame.value(packet), out, at + 1);
            at += 1 + packet.size();
        }
        int sum = 0;
        for (int i = 0; i < n + 2; i++) {
            sum += out[i] & 0xff;
        }
        out[n + 2] = (byte) (-sum);
        return out;
    }

    /** A 16-bit two's complement value from its high and low bytes. */
    public static int int16(byte high, byte low) {
        return (short) (((high & 0xff) << 8) | (low & 0xff));
    }

    private static byte[] withTwoInt16(int opcode, int first, int second) {
        return new byte[] {(byte) opcode, (byte) (first >> 8), (byte) first, (byte) (second >> 8), (byte) second};
    }

    private static byte[] withIds(int opcode, List<SensorPacket> packets) {
        if (packets.size() > 255) {
            throw new IllegalArgumentException("at most 255 packets, not " + packets.size());
        }
        byte[] out = new byte[packets.size() + 2];
        out[0] = (byte) opcode;
        out[1] = (byte) packets.size();
        for (int i = 0; i < packets.size(); i++) {
            out[i + 2] = (byte) packets.get(i).id();
        }
        return out;
    }

    private static byte[] bytes(int... values) {
        byte[] out = new byte[values.length];
        for (int i = 0; i < values.length; i++) {
            out[i] = (byte) values[i];
        }
        return out;
    }

    private static int clamp(int value, int limit) {
        return Math.max(-limit, Math.min(limit, value));
    }
}
