package org.starl.cli;

import org.starl.runtime.platform.Actuators;

/** A real robot's driver as {@code starl run} sees it: the actuators behind the watchdog's switch. */
interface Hardware {
    /** What the tracker drives. */
    Actuators actuators();

    /** No recent fix: stop moving and drop commands (Create: wheels 0; drone: hover). Called on the clock. */
    void hold();

    /** Fixes are back. Called on the clock. */
    void release();

    /** Why the link to the robot failed, or null. Called on the clock. */
    String failure();

    /** The run ends: leave the robot safe (Create: drive 0, passive; drone: land). Called on the clock. */
    void park();

    /** True once the robot is safe after {@link #park()} (the drone has landed). Any thread. */
    boolean parked();

    /** Closes the link, after the clock has stopped (the drone's driver needs the clock to land). */
    void close();
}
