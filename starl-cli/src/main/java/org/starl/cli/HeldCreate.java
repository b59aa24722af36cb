package org.starl.cli;

import org.starl.platforms.irobotcreate.CreateActuators;

/**
 * The Create's actuators behind a switch the position watchdog throws: while held (no recent
 * position fix, or the run is stopping) the wheels are stopped and drive commands are dropped.
 * Held from the start, until the first fix.
 */
final class HeldCreate implements CreateActuators {
    private final CreateActuators wheels;
    private volatile boolean held = true;

    HeldCreate(CreateActuators wheels) {
        this.wheels = wheels;
    }

    /** Stops the wheels and drops commands until {@link #release()}. */
    synchronized void hold() {
        held = true;
        wheels.stop();
    }

    /** Lets commands through again. */
    synchronized void release() {
        held = false;
    }

    boolean isHeld() {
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
