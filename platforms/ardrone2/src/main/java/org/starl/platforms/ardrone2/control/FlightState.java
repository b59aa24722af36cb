package org.starl.platforms.ardrone2.control;

/**
 * The flight states of the drone's firmware, as its navdata reports them (the major control
 * state, {@code ctrl_state >> 16}). Only {@link #HOVERING} and {@link #FLYING} accept flight
 * commands; take-off and landing run to their end by themselves.
 */
public enum FlightState {
    /** On the ground, motors off or idle. */
    LANDED(2),
    /** In the air under the pilot's pitch, roll, yaw speed and gaz. */
    FLYING(3),
    /** In the air, the firmware holding zero ground speed and altitude. */
    HOVERING(4),
    /** Spinning up and climbing to the take-off altitude. */
    TAKING_OFF(6),
    /** Descending to the ground. */
    LANDING(8),
    /** Motors cut (emergency): falls, then lies on the ground until the emergency is reset. */
    EMERGENCY(0);

    private final int navdataCode;

    FlightState(int navdataCode) {
        this.navdataCode = navdataCode;
    }

    /** The major control state in navdata ({@code ctrl_state >> 16}). */
    public int navdataCode() {
        return navdataCode;
    }

    /** True in the two states that accept pitch, roll, yaw speed and gaz. */
    public boolean acceptsFlightCommands() {
        return this == HOVERING || this == FLYING;
    }

    /**
     * The state a navdata major control state stands for; codes the firmware uses for other
     * transitions (init, test, go-to-fix, looping) count as {@link #FLYING} when airborne is
     * set and {@link #LANDED} otherwise.
     */
    public static FlightState fromNavdata(int majorState, boolean airborne, boolean emergency) {
        if (emergency) {
            return EMERGENCY;
        }
        for (FlightState state : values()) {
            if (state != EMERGENCY && state.navdataCode == majorState) {
                return state;
            }
        }
        return airborne ? FLYING : LANDED;
    }
}
