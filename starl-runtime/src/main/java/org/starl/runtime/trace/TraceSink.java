package org.starl.runtime.trace;

import java.util.List;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;

/**
 * Where one robot's runtime reports what happened, in the vocabulary of the trace format
 * (the trace format of docs/simulator.md). Times are the robot clock's microseconds. Every method has an empty default,
 * so a sink implements only what it records; {@link #NONE} records nothing.
 *
 * <p>Calls arrive on the robot's clock, one at a time.
 */
public interface TraceSink {

    /** A sink that ignores every event. */
    TraceSink NONE = new TraceSink() { };

    /** {@code currentPos} was updated; {@code yawRad} is the heading, counter-clockwise from +x. */
    default void position(long timeMicros, ItemPosition position, double yawRad) { }

    /** A {@code doReachAvoid} call completed. */
    default void reachAvoid(long timeMicros, ItemPosition target, Obstacles unsafe) { }

    /** A control flag changed; all three are given. */
    default void flags(long timeMicros, boolean active, boolean done, boolean failed) { }

    /** The planner found a safe path; {@code nodes} is the size of the tree it grew. */
    default void planFound(long timeMicros, List<ItemPosition> waypoints, double lengthMm, int nodes) { }

    /** The planner gave up: no safe path; {@code active} is cleared. */
    default void planGaveUp(long timeMicros, String reason, int nodes) { }

    /** The effect of block {@code name} ran. */
    default void block(long timeMicros, String name) { }

    /** A shared variable's value changed at this robot; {@code owner} is the sw slot, -1 for sharedmw. */
    default void shared(long timeMicros, String name, int owner, Object value) { }

    /** The program called {@code log}, or the runtime logged on its behalf. */
    default void log(long timeMicros, String text) { }

    /**
     * The program stopped for good: because of a run-time error ({@code reason} says which block
     * and why), or because the robot was stopped ({@code reason} begins "the robot was stopped").
     */
    default void programStopped(long timeMicros, String reason) { }
}
