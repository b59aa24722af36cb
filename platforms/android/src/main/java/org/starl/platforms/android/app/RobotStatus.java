package org.starl.platforms.android.app;

/**
 * What the phone shows of its robot, at one moment.
 *
 * @param state      where the robot is in its life
 * @param robotId    the robot's participant id (-1 before a config was read)
 * @param fixAgeMs   how long ago the last position fix of this robot arrived, ms; -1 if none has
 * @param staleMs    how old a fix may be before the robot holds, ms
 * @param active     the controller's {@code active} flag
 * @param done       its {@code done} flag
 * @param failed     its {@code failed} flag
 * @param peersHeard how many other robots were heard from in the last 5 s
 * @param peers      how many other robots there are
 * @param lastLine   the last line the robot logged, or the reason it failed; "" if none
 */
public record RobotStatus(State state, int robotId, long fixAgeMs, long staleMs, boolean active, boolean done,
                          boolean failed, int peersHeard, int peers, String lastLine) {

    /** The robot's life. */
    public enum State {
        /** Nothing runs. */
        STOPPED,
        /** Connecting to the Create over Bluetooth. */
        CONNECTING,
        /** Connected; the program waits for the first position fix. */
        WAITING_FOR_FIX,
        /** The program runs. */
        RUNNING,
        /** Fixes are stale: the wheels are stopped until they come back. */
        HOLDING,
        /** The robot could not start or failed; it is stopped. */
        FAILED
    }

    /** No robot. */
    public static final RobotStatus STOPPED = new RobotStatus(State.STOPPED, -1, -1, 0, false, false, false, 0, 0, "");

    /** True while the service must keep running: connecting or connected. */
    public boolean live() {
        return state == State.CONNECTING || state == State.WAITING_FOR_FIX || state == State.RUNNING
                || state == State.HOLDING;
    }
}
