package org.starl.platforms.ardrone2.control;

import org.starl.runtime.platform.Actuators;

/**
 * The AR.Drone's commands (paper Table 1), implemented alike by the plant model and by the
 * AT-command driver, so that the tracker drives either.
 *
 * <p>{@link #takeOff()}, {@link #land()} and {@link #hover()} are modes, used one at a time.
 * The four set-points can be combined freely; each keeps its value until set again or until
 * {@link #hover()} zeroes them all. The firmware ignores set-points unless the drone is
 * {@linkplain FlightState#acceptsFlightCommands() hovering or flying}. Set-points beyond the
 * {@link DroneLimits} are clamped to them.
 *
 * <p>Signs follow the drone's own conventions for pitch and roll, and StarL's for yaw:
 * negative pitch is nose down (forward); positive roll is right side down (to the right);
 * positive yaw speed is counter-clockwise seen from above, like {@code Pose.yawRad}.
 */
public interface DroneControl extends Actuators {

    /** Starts the take-off if landed; otherwise does nothing. */
    void takeOff();

    /** Starts the landing if in the air; otherwise does nothing. */
    void land();

    /** Leaves the set-points: the firmware holds zero ground speed and the altitude. */
    void hover();

    /** Yaw rate set-point, rad/s, counter-clockwise positive. */
    void setYawSpeed(double yawRateRadPerS);

    /** Pitch set-point, rad; negative tilts the nose down and flies forward. */
    void setPitch(double pitchRad);

    /** Roll set-point, rad; positive tilts the right side down and flies to the right. */
    void setRoll(double rollRad);

    /** Vertical speed set-point, mm/s, positive up. */
    void setGaz(double verticalSpeedMmPerS);

    /** The flight state now: the model's own, or the last one the drone reported in navdata. */
    FlightState flightState();

    /** The limits the set-points are clamped to. */
    DroneLimits limits();

    /** Hovers: how an aircraft stops. */
    @Override
    default void stop() {
        hover();
    }
}
