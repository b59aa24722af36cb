package org.starl.platforms.irobotcreate.driver;

/**
 * The Open Interface's single sensor packets, ids 7–58 (Create 1 defines 7–42, the Create 2
 * adds 43–58), with their sizes: a stream frame can only be parsed knowing every packet's
 * size. Two-byte values are big-endian; {@code signed} ones two's complement.
 */
public enum SensorPacket {
    /** Bumps (right 0x01, left 0x02) and wheel drops (right 0x04, left 0x08, caster 0x10). */
    BUMPS_WHEEL_DROPS(7, 1, false),
    WALL(8, 1, false),
    CLIFF_LEFT(9, 1, false),
    CLIFF_FRONT_LEFT(10, 1, false),
    CLIFF_FRONT_RIGHT(11, 1, false),
    CLIFF_RIGHT(12, 1, false),
    VIRTUAL_WALL(13, 1, false),
    OVERCURRENTS(14, 1, false),
    DIRT_DETECT(15, 1, false),
    UNUSED_16(16, 1, false),
    INFRARED_OMNI(17, 1, false),
    BUTTONS(18, 1, false),
    /** Distance travelled since it was last read, mm (mean of the wheels, forward positive). */
    DISTANCE(19, 2, true),
    /** Angle turned since it was last read, degrees, counter-clockwise positive. */
    ANGLE(20, 2, true),
    CHARGING_STATE(21, 1, false),
    /** Battery voltage, mV. */
    VOLTAGE(22, 2, false),
    /** Battery current, mA (discharge negative). */
    CURRENT(23, 2, true),
    /** Battery temperature, °C. */
    TEMPERATURE(24, 1, true),
    /** Battery charge, mAh. */
    BATTERY_CHARGE(25, 2, false),
    /** Battery capacity, mAh. */
    BATTERY_CAPACITY(26, 2, false),
    WALL_SIGNAL(27, 2, false),
    CLIFF_LEFT_SIGNAL(28, 2, false),
    CLIFF_FRONT_LEFT_SIGNAL(29, 2, false),
    CLIFF_FRONT_RIGHT_SIGNAL(30, 2, false),
    CLIFF_RIGHT_SIGNAL(31, 2, false),
    CARGO_BAY_DIGITAL_INPUTS(32, 1, false),
    CARGO_BAY_ANALOG_SIGNAL(33, 2, false),
    CHARGING_SOURCES(34, 1, false),
    /** The Open Interface mode: 0 off, 1 passive, 2 safe, 3 full ({@link OiMode}). */
    OI_MODE(35, 1, false),
    SONG_NUMBER(36, 1, false),
    SONG_PLAYING(37, 1, false),
    STREAM_PACKET_COUNT(38, 1, false),
    REQUESTED_VELOCITY(39, 2, true),
    REQUESTED_RADIUS(40, 2, true),
    REQUESTED_RIGHT_VELOCITY(41, 2, true),
    REQUESTED_LEFT_VELOCITY(42, 2, true),
    /** Left wheel encoder counts (Create 2), a 16-bit counter that wraps. */
    LEFT_ENCODER_COUNTS(43, 2, true),
    /** Right wheel encoder counts (Create 2), a 16-bit counter that wraps. */
    RIGHT_ENCODER_COUNTS(44, 2, true),
    LIGHT_BUMPER(45, 1, false),
    LIGHT_BUMP_LEFT_SIGNAL(46, 2, false),
    LIGHT_BUMP_FRONT_LEFT_SIGNAL(47, 2, false),
    LIGHT_BUMP_CENTER_LEFT_SIGNAL(48, 2, false),
    LIGHT_BUMP_CENTER_RIGHT_SIGNAL(49, 2, false),
    LIGHT_BUMP_FRONT_RIGHT_SIGNAL(50, 2, false),
    LIGHT_BUMP_RIGHT_SIGNAL(51, 2, false),
    INFRARED_LEFT(52, 1, false),
    INFRARED_RIGHT(53, 1, false),
    LEFT_MOTOR_CURRENT(54, 2, true),
    RIGHT_MOTOR_CURRENT(55, 2, true),
    MAIN_BRUSH_MOTOR_CURRENT(56, 2, true),
    SIDE_BRUSH_MOTOR_CURRENT(57, 2, true),
    STASIS(58, 1, false);

    private static final SensorPacket[] BY_ID = new SensorPacket[256];

    static {
        for (SensorPacket packet : values()) {
            BY_ID[packet.id] = packet;
        }
    }

    private final int id;
    private final int size;
    private final boolean signed;

    SensorPacket(int id, int size, boolean signed) {
        this.id = id;
        this.size = size;
        this.signed = signed;
    }

    /** The packet id on the wire. */
    public int id() {
        return id;
    }

    /** Data bytes of the packet: 1 or 2. */
    public int size() {
        return size;
    }

    /** True if the value is two's complement. */
    public boolean signed() {
        return signed;
    }

    /** The packet with {@code id}, or null if there is none (group packets 0–6 and 100–107 included). */
    public static SensorPacket byId(int id) {
        return id >= 0 && id < BY_ID.length ? BY_ID[id] : null;
    }

    /** The value of the packet's data bytes at {@code data[offset]}. */
    public int decode(byte[] data, int offset) {
        if (size == 1) {
            return signed ? data[offset] : data[offset] & 0xff;
        }
        int raw = ((data[offset] & 0xff) << 8) | (data[offset + 1] & 0xff);
        return signed ? (short) raw : raw;
    }

    /**
     * Writes {@code value} as the packet's data bytes at {@code data[offset]}, clamped to
     * the packet's range (a 16-bit counter, such as an encoder's, is wrapped instead).
     */
    public void encode(int value, byte[] data, int offset) {
        int v = value;
        boolean wraps = this == LEFT_ENCODER_COUNTS || this == RIGHT_ENCODER_COUNTS;
        if (!wraps) {
            int min = signed ? -(1 << (8 * size - 1)) : 0;
            int max = signed ? (1 << (8 * size - 1)) - 1 : (1 << (8 * size)) - 1;
            v = Math.max(min, Math.min(max, value));
        }
        if (size == 1) {
            data[offset] = (byte) v;
        } else {
            data[offset] = (byte) (v >> 8);
            data[offset + 1] = (byte) v;
        }
    }
}
