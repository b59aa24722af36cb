package org.starl.platforms.ardrone2.driver;

/**
 * One decoded navdata packet (UDP 5554).
 *
 * @param state      the drone's state bits ({@link #FLYING_BIT}, ...)
 * @param sequence   the packet's sequence number, unsigned 32-bit
 * @param visionFlag the vision flag word
 * @param demo       the demo option (tag 0), or null if the packet has none (bootstrap mode)
 */
public record Navdata(int state, long sequence, int visionFlag, NavdataDemo demo) {
    /** The first word of every packet. */
    public static final int HEADER = 0x55667788;
    /** State bit 0: in the air. */
    public static final int FLYING_BIT = 1;
    /** State bit 6: a configuration command was received (acknowledge it with {@code CTRL=5,0}). */
    public static final int COMMAND_ACK_BIT = 1 << 6;
    /** State bit 10: navdata in demo mode. */
    public static final int DEMO_MODE_BIT = 1 << 10;
    /** State bit 11: navdata bootstrap, waiting for {@code general:navdata_demo}. */
    public static final int BOOTSTRAP_BIT = 1 << 11;
    /** State bit 13: communication lost. */
    public static final int COM_LOST_BIT = 1 << 13;
    /** State bit 15: battery low. */
    public static final int LOW_BATTERY_BIT = 1 << 15;
    /** State bit 30: the communication watchdog has fired; send {@code COMWDG}. */
    public static final int COM_WATCHDOG_BIT = 1 << 30;
    /** State bit 31: emergency. */
    public static final int EMERGENCY_BIT = 1 << 31;

    /** True if state bit {@code mask} is set. */
    public boolean has(int mask) {
        return (state & mask) != 0;
    }
}
