package org.starl.platforms.irobotcreate.driver;

/** The Open Interface's modes, as sensor packet 35 reports them. */
public enum OiMode {
    /** Powered on, not listening to anything but Start. */
    OFF,
    /** Started: sensors answer, actuators ignore commands. */
    PASSIVE,
    /** Commands drive the robot; a wheel drop or cliff stops it and falls back to passive. */
    SAFE,
    /** Commands drive the robot, with no safety reflexes. */
    FULL;

    /** The mode with packet-35 code {@code code}, or null. */
    public static OiMode ofCode(int code) {
        return code >= 0 && code < values().length ? values()[code] : null;
    }

    /** The packet-35 code: 0 off, 1 passive, 2 safe, 3 full. */
    public int code() {
        return ordinal();
    }

    /** True if drive commands move the robot in this mode. */
    public boolean drives() {
        return this == SAFE || this == FULL;
    }
}
