package org.starl.runtime.platform;

import java.io.IOException;
import org.starl.runtime.time.Clock;

/**
 * A real robot as {@code starl run} drives it: the platform's driver behind the position
 * watchdog's switch. A platform that can be driven for real provides one through
 * {@link Platform#link(LinkSettings)}.
 */
public interface RobotLink {

    /** What the tracker drives. */
    Actuators actuators();

    /** No recent fix: stop moving and drop commands (wheels stopped; hover). Called on the clock. */
    void hold();

    /** Fixes are back: let commands through again. Called on the clock. */
    void release();

    /** Why the link to the robot failed, or null while it works. Called on the clock. */
    String failure();

    /** The run ends: leave the robot safe (wheels stopped, passive; landed). Called on the clock. */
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
