package org.starl.sim.check;

import java.util.List;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;

/**
 * A trace as the checker needs it: per robot, its parameters and the changes of
 * {@code currentPos}, the calls and the flags, in time order; {@code endS} is the time of the
 * last line; {@code completeness} says whether the trace has its end line.
 */
public record Trace(String scenario, List<RobotTrace> robots, double endS, TraceCompleteness completeness) {

    /** A complete trace (tests make them). */
    public Trace(String scenario, List<RobotTrace> robots, double endS) {
        this(scenario, robots, endS, new TraceCompleteness(true, 0));
    }

    /**
     * One robot's parameters (from the header) and its events.
     *
     * @param radiusMm the robot's body radius, for the gaps between robots ({@link RobotGaps})
     * @param dims     2 for a ground robot (distances in the plane), 3 for an aerial one
     */
    public record RobotTrace(int id, String platform, double qdMm, double dtS, double radiusMm, int dims,
                             List<Event> events) {
    }

    /** An event of one robot that the semantics speak of. */
    public sealed interface Event {
        /** Seconds. */
        double t();
    }

    /** {@code currentPos} became {@code position}. */
    public record Position(double t, ItemPosition position) implements Event {
    }

    /** A {@code doReachAvoid} call completed. */
    public record Call(double t, ItemPosition target, Obstacles unsafe) implements Event {
    }

    /** The flags became these. */
    public record Flags(double t, boolean active, boolean done, boolean failed) implements Event {
    }
}
