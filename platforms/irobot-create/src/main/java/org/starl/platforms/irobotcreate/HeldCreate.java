package org.starl.platforms.irobotcreate;

import org.starl.platforms.irobotcreate.control.CreateActuators;

/**
 * The Create's actuators behind the link's switch: while held (before the robot's first
 * position fix, and once the run is stopping) the wheels are stopped and drive commands are
 * dropped. Held from the start. A stale feed later on is held by the controller, through the
 * tracker, not by this switch.
 */
public final class HeldCreate implements CreateActuators {
    private final CreateActuators wheels;
    private volatile boolean held = true;

    /** The switch in front of {@code wheels}, held. */
    public HeldCreate(CreateActuators wheels) {
        this.wheels = wheels;
    }

    /** Stops the wheels and drops commands until {@link #release()}. */
    public synchronized void hold() {
        held = true;
        wheels.stop();
    }

    /** Lets commands through again. */
    public synchronized void release() {
        held = false;
    }

    /** True while commands are dropped. */
    public boolean isHeld() {
        return held;
    }

    @Override
    public synchronized void straight(double speedMmPerS) {
        if (!held) {
            wheels.straight(speedMmPerS);
        }
    }

    @Override
    public synchronized void turn(double rateRadPerS) {
        if (!held) {
            wheels.turn(rateRadPerS);
        }
    }

    @Override
    public synchronized void curve(double speedMmPerS, double radiusMm) {
        if (!held) {
            wheels.curve(speedMmPerS, radiusMm);
        }
    }

    @Override
    public synchronized void stop() {
        wheels.stop();
    }
}
