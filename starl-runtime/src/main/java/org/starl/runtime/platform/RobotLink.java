package org.starl.runtime.platform;

import java.io.IOException;
import org.starl.runtime.time.Clock;

/**
 * A real robot as {@code starl run} and the phone drive it: the platform's driver behind a
 * switch that keeps it still from the moment the link opens until {@link #release()}, the
 * robot's first position fix. A platform that can be driven for real provides one through
 * {@link Platform#link(LinkSettings)}; {@link org.starl.runtime.RobotHost} wires it.
 *
 * <p>A stale position feed is not the link's to hold: the controller holds the robot through
 * its tracker, once (see {@link org.starl.runtime.RobotHost}).
 */
public interface RobotLink {

    /** What the tracker drives. */
    Actuators actuators();

    /** The first position fix: let the tracker's commands through. Called once, on the clock. */
    void release();

    /** Why the link to the robot failed, or null while it works. Called on the clock. */
    String failure();

    /** The run ends: hold the robot again and leave it safe (wheels stopped, passive; landed). Called on the clock. */
    void park();

    /** True once the robot is safe after {@link #park()} (an aircraft has landed). Any thread. */
    boolean parked();

    /** Closes the link, after the clock has stopped. */
    void close();

    /** A checked way to reach one robot, opened once its clock runs. */
    interface Opener {
        /** Where the robot is reached, for messages: a device, an address. */
        String where();

        /** Opens the link; the clock is the robot's (a driver may run its command cadence on it). */
        RobotLink open(Clock clock) throws IOException;
    }
}
