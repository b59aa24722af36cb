package org.starl.platforms.ardrone2.driver;

/**
 * The demo option of navdata (tag 0, 148 bytes with its header), the first fields of which
 * the driver uses. Angles in millidegrees; pitch and roll with the PCMD signs (negative pitch
 * nose down, positive roll right side down), yaw positive clockwise (as seen from above).
 *
 * @param controlState    the control state word; the flight state is {@link #majorState()}
 * @param batteryPercent  battery charge, %
 * @param pitchMilliDeg   θ
 * @param rollMilliDeg    φ
 * @param yawMilliDeg     ψ, clockwise positive
 * @param altitudeMm      height above the ground
 * @param vxMmPerS        speed forward in the drone's frame
 * @param vyMmPerS        speed to the right in the drone's frame
 * @param vzMmPerS        speed up
 */
public record NavdataDemo(int controlState, int batteryPercent, float pitchMilliDeg, float rollMilliDeg,
                          float yawMilliDeg, int altitudeMm, float vxMmPerS, float vyMmPerS, float vzMmPerS) {
    /** The option's tag. */
    public static final int TAG = 0;
    /** The option's size, its 4-byte header included. */
    public static final int SIZE = 148;

    /** The major control state ({@code controlState >> 16}): 2 landed, 3 flying, 4 hovering, 6 take-off, 8 landing. */
    public int majorState() {
        return controlState >>> 16;
    }
}
