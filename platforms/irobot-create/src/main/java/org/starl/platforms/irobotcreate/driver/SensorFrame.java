package org.starl.platforms.irobotcreate.driver;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;

/**
 * The sensor values of one stream frame or one Sensors/Query List reply: the packets it
 * carried, in order, and their values. Immutable.
 */
public final class SensorFrame {
    private static final int COUNT = SensorPacket.values().length;

    private final List<SensorPacket> packets;
    private final int[] values;
    private final boolean[] present;

    private SensorFrame(List<SensorPacket> packets, int[] values, boolean[] present) {
        this.packets = packets;
        this.values = values;
        this.present = present;
    }

    /** Collects the values of a frame, in wire order. */
    public static final class Builder {
        private final List<SensorPacket> packets = new ArrayList<>();
        private final int[] values = new int[COUNT];
        private final boolean[] present = new boolean[COUNT];

        /** Adds {@code packet} with {@code value}; a packet given twice keeps its last value. */
        public Builder put(SensorPacket packet, int value) {
            if (!present[packet.ordinal()]) {
                packets.add(packet);
            }
            present[packet.ordinal()] = true;
            values[packet.ordinal()] = value;
            return this;
        }

        /** The frame. */
        public SensorFrame build() {
            return new SensorFrame(Collections.unmodifiableList(new ArrayList<>(packets)), values.clone(),
                    present.clone());
        }
    }

    /** A new builder. */
    public static Builder builder() {
        return new Builder();
    }

    /**
     * Parses {@code length} bytes of {@code [id][data]...} pairs at {@code data[offset]}, as
     * inside a stream frame. Returns null if an id is unknown or a packet's data runs past
     * the end.
     */
    public static SensorFrame parseTagged(byte[] data, int offset, int length) {
        Builder builder = new Builder();
        int at = offset;
        int end = offset + length;
        while (at < end) {
            SensorPacket packet = SensorPacket.byId(data[at] & 0xff);
            if (packet == null || at + 1 + packet.size() > end) {
                return null;
            }
            builder.put(packet, packet.decode(data, at + 1));
            at += 1 + packet.size();
        }
        return builder.build();
    }

    /** Parses the untagged reply to a Sensors or Query List request for {@code requested}. */
    public static SensorFrame parseReply(List<SensorPacket> requested, byte[] data, int offset) {
        Builder builder = new Builder();
        int at = offset;
        for (SensorPacket packet : requested) {
            builder.put(packet, packet.decode(data, at));
            at += packet.size();
        }
        return builder.build();
    }

    /** The packets this frame carried, in wire order. */
    public List<SensorPacket> packets() {
        return packets;
    }

    /** True if this frame carried {@code packet}. */
    public boolean has(SensorPacket packet) {
        return present[packet.ordinal()];
    }

    /**
     * The value of {@code packet}.
     *
     * @throws IllegalStateException if the frame did not carry it
     */
    public int value(SensorPacket packet) {
        if (!present[packet.ordinal()]) {
            throw new IllegalStateException("this frame carries no packet " + packet.id() + " (" + packet + ")");
        }
        return values[packet.ordinal()];
    }

    /** The value of {@code packet}, or {@code otherwise} if the frame did not carry it. */
    public int valueOr(SensorPacket packet, int otherwise) {
        return present[packet.ordinal()] ? values[packet.ordinal()] : otherwise;
    }

    /** True if the left bumper is pressed (packet 7, bit 0x02). */
    public boolean bumpLeft() {
        return (value(SensorPacket.BUMPS_WHEEL_DROPS) & 0x02) != 0;
    }

    /** True if the right bumper is pressed (packet 7, bit 0x01). */
    public boolean bumpRight() {
        return (value(SensorPacket.BUMPS_WHEEL_DROPS) & 0x01) != 0;
    }

    /** Distance since the last read, mm (packet 19). */
    public int distanceMm() {
        return value(SensorPacket.DISTANCE);
    }

    /** Angle since the last read, degrees counter-clockwise (packet 20). */
    public int angleDeg() {
        return value(SensorPacket.ANGLE);
    }

    /** Battery voltage, mV (packet 22). */
    public int voltageMv() {
        return value(SensorPacket.VOLTAGE);
    }

    /** Battery charge, mAh (packet 25). */
    public int chargeMah() {
        return value(SensorPacket.BATTERY_CHARGE);
    }

    /** Battery capacity, mAh (packet 26). */
    public int capacityMah() {
        return value(SensorPacket.BATTERY_CAPACITY);
    }

    /** The Open Interface mode (packet 35), or null for a code outside 0..3. */
    public OiMode oiMode() {
        return OiMode.ofCode(value(SensorPacket.OI_MODE));
    }

    /** Left encoder counts (packet 43). */
    public int leftEncoderCounts() {
        return value(SensorPacket.LEFT_ENCODER_COUNTS);
    }

    /** Right encoder counts (packet 44). */
    public int rightEncoderCounts() {
        return value(SensorPacket.RIGHT_ENCODER_COUNTS);
    }

    @Override
    public boolean equals(Object other) {
        if (!(other instanceof SensorFrame)) {
            return false;
        }
        SensorFrame that = (SensorFrame) other;
        if (!packets.equals(that.packets)) {
            return false;
        }
        for (SensorPacket packet : packets) {
            if (values[packet.ordinal()] != that.values[packet.ordinal()]) {
                return false;
            }
        }
        return true;
    }

    @Override
    public int hashCode() {
        int hash = packets.hashCode();
        for (SensorPacket packet : packets) {
            hash = 31 * hash + values[packet.ordinal()];
        }
        return hash;
    }

    @Override
    public String toString() {
        StringBuilder text = new StringBuilder("SensorFrame{");
        for (int i = 0; i < packets.size(); i++) {
            SensorPacket packet = packets.get(i);
            text.append(i == 0 ? "" : ", ").append(packet.id()).append('=').append(values[packet.ordinal()]);
        }
        return text.append('}').toString();
    }
}
