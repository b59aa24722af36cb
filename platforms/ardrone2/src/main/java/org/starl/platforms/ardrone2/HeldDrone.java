package org.starl.platforms.ardrone2;

import org.starl.platforms.ardrone2.control.DroneControl;
import org.starl.platforms.ardrone2.control.DroneLimits;
import org.starl.platforms.ardrone2.control.FlightState;

/**
 * The drone's controls behind the link's switch: while held (before the robot's first
 * position fix, and once the run is stopping) the drone hovers and attitude, gaz, yaw and
 * take-off commands are dropped; {@link #land()} always passes. Held from the start. A stale
 * feed later on is held by the controller, through the tracker, not by this switch.
 */
public final class HeldDrone implements DroneControl {
    private final DroneControl drone;
    private boolean held = true;

    /** The switch in front of {@code drone}, held. */
    public HeldDrone(DroneControl drone) {
        this.drone = drone;
    }

    /** Hovers and drops commands until {@link #release()}. */
    public synchronized void hold() {
        held = true;
        drone.hover();
    }

    /** Lets commands through again. */
    public synchronized void release() {
        held = false;
    }

    /** True while commands are dropped. */
    public synchronized boolean isHeld() {
        return held;
    }

    @Override
    public synchronized void takeOff() {
        if (!held) {
            drone.takeOff();
        }
    }

    @Override
    public synchronized void land() {
        drone.land();
    }

    @Override
    public synchronized void hover() {
        drone.hover();
    }

    @Override
    public synchronized void setYawSpeed(double yawRateRadPerS) {
        if (!held) {
            drone.setYawSpeed(yawRateRadPerS);
        }
    }

    @Override
    public synchronized void setPitch(double pitchRad) {
        if (!held) {
            drone.setPitch(pitchRad);
        }
    }

    @Override
    public synchronized void setRoll(double rollRad) {
        if (!held) {
            drone.setRoll(rollRad);
        }
    }

    @Override
    public synchronized void setGaz(double verticalSpeedMmPerS) {
        if (!held) {
            drone.setGaz(verticalSpeedMmPerS);
        }
    }

    @Override
    public FlightState flightState() {
        return drone.flightState();
    }

    @Override
    public DroneLimits limits() {
        return drone.limits();
    }
}
