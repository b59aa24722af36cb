package org.starl.platforms.ardrone2.driver;

import java.nio.charset.StandardCharsets;
import java.util.Locale;

/**
 * One AT command of the AR.Drone's command channel (UDP 5556), without its sequence number:
 * {@code AT*NAME=seq,arguments\r} once {@link #encode(long) encoded}. Float arguments travel
 * as the decimal of their IEEE-754 bits ({@link #floatBits(float)}).
 *
 * @param name      the command's name, e.g. {@code REF}
 * @param arguments what follows the sequence number, comma-separated; empty for none
 */
public record AtCommand(String name, String arguments) {
    /** The bits {@code AT*REF} always carries (18, 20, 22, 24 and 28): alone, they land. */
    public static final int REF_BASE = 290_717_696;
    /** {@code AT*REF} bit 8: toggles the emergency state (motors cut). */
    public static final int REF_EMERGENCY_BIT = 1 << 8;
    /** {@code AT*REF} bit 9: take off (and stay flying) while set; land when cleared. */
    public static final int REF_TAKE_OFF_BIT = 1 << 9;
    /** {@code AT*CTRL} mode that acknowledges a configuration (clears navdata state bit 6). */
    public static final int CTRL_ACK_CONTROL_MODE = 5;

    /** Take-off or land, and the emergency toggle. */
    public static AtCommand ref(int bits) {
        return new AtCommand("REF", Integer.toString(bits));
    }

    /** {@code AT*REF} that takes off. */
    public static AtCommand takeOff() {
        return ref(REF_BASE | REF_TAKE_OFF_BIT);
    }

    /** {@code AT*REF} that lands. */
    public static AtCommand land() {
        return ref(REF_BASE);
    }

    /**
     * Progressive command: {@code flag} 0 hovers (the arguments are ignored), 1 flies with
     * them, each a fraction -1..1 of its limit: roll (positive to the right), pitch (negative
     * forward), gaz (positive up), yaw (positive clockwise).
     */
    public static AtCommand pcmd(int flag, float roll, float pitch, float gaz, float yaw) {
        return new AtCommand("PCMD", flag + "," + floatBits(roll) + "," + floatBits(pitch) + "," + floatBits(gaz) + ","
                + floatBits(yaw));
    }

    /** {@code AT*PCMD} that hovers. */
    public static AtCommand hover() {
        return pcmd(0, 0, 0, 0, 0);
    }

    /** Flat trim: the drone takes its current attitude as level. On the ground only. */
    public static AtCommand flatTrim() {
        return new AtCommand("FTRIM", "");
    }

    /** Resets the communication watchdog. */
    public static AtCommand comWatchdog() {
        return new AtCommand("COMWDG", "");
    }

    /** Sets a configuration key; the drone acknowledges with navdata state bit 6. */
    public static AtCommand config(String key, String value) {
        return new AtCommand("CONFIG", quote(key) + "," + quote(value));
    }

    /** Control command, e.g. {@code CTRL=seq,5,0} acknowledging a configuration. */
    public static AtCommand ctrl(int mode, int argument) {
        return new AtCommand("CTRL", mode + "," + argument);
    }

    /** The IEEE-754 bits of {@code value} as a signed int: -0.8 → -1085485875, 0.5 → 1056964608. */
    public static int floatBits(float value) {
        return Float.floatToIntBits(value);
    }

    /** A configuration value for a float setting, as the SDK writes it. */
    public static String configFloat(double value) {
        return String.format(Locale.ROOT, "%.6f", value);
    }

    /** The command's text with sequence number {@code sequence}, ending in a carriage return. */
    public String encode(long sequence) {
        return "AT*" + name + "=" + sequence + (arguments.isEmpty() ? "" : "," + arguments) + "\r";
    }

    /** The encoded command's length in bytes (ASCII). */
    int encodedLength(long sequence) {
        return encode(sequence).getBytes(StandardCharsets.US_ASCII).length;
    }

    private static String quote(String text) {
        return "\"" + text.replace("\"", "") + "\"";
    }
}
