package org.starl.sim.trace;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.List;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;

/**
 * A trace as {@link TraceReader} reads it, once: the header, the world, each robot's events in
 * the order of the file, the faults and the end. The checker's {@code Trace} and the plots' and
 * replay's {@link RecordedRun} are projections of it.
 *
 * @param header       the run and its robots
 * @param world        the {@code world} event; {@link World#NONE} for a trace without one or a reading that skips it
 * @param robots       each robot of the header with its events, in id order
 * @param faults       the scripted faults, in time order
 * @param endS         the time of the last line, s
 * @param endReason    the {@code end} line's reason; "" without one
 * @param completeness whether the trace has its end line
 */
public record TraceModel(TraceHeader header, World world, List<RobotEvents> robots, List<Fault> faults, double endS,
                         String endReason, TraceCompleteness completeness) {

    /** The world's bounds, obstacles and waypoints. */
    public record World(ItemPosition min, ItemPosition max, Obstacles obstacles, List<ItemPosition> waypoints) {
        /** What a trace without a {@code world} event has: empty bounds at the origin, nothing in them. */
        public static final World NONE = new World(ItemPosition.ORIGIN, ItemPosition.ORIGIN, Obstacles.NONE, List.of());
    }

    /** One robot of the header and its events, in the order of the file (which is time order). */
    public record RobotEvents(TraceHeader.Robot robot, List<Event> events) {
    }

    /** An event of one robot. */
    public sealed interface Event {
        /** Seconds. */
        double t();
    }

    /** {@code currentPos} became {@code position}, facing {@code yaw} (radians; 0 where the line has none). */
    public record Pose(double t, ItemPosition position, double yaw) implements Event {
    }

    /** A {@code doReachAvoid} call completed; {@code unsafe} is {@link Obstacles#NONE} where the reading skips it. */
    public record Call(double t, ItemPosition target, Obstacles unsafe) implements Event {
    }

    /** The control flags became these. */
    public record Flags(double t, boolean active, boolean done, boolean failed) implements Event {
    }

    /**
     * The robot's program stopped for good at {@code t}: a run-time error, or the robot was
     * stopped (the {@code stopped} event); {@code reason} says which.
     */
    public record Stopped(double t, String reason) implements Event {
    }

    /** The planner found {@code waypoints}. */
    public record Plan(double t, List<ItemPosition> waypoints) implements Event {
    }

    /** A shared variable's value (as JSON text) at the robot changed; {@code owner} is -1 where the line has none. */
    public record SharedValue(double t, String name, int owner, String value) implements Event {
    }

    /** A recorded program variable has {@code value} from {@code t} on (the {@code var} event). */
    public record VariableValue(double t, String name, JsonNode value) implements Event {
    }

    /** The robot touched something: {@code "wall"}, {@code "obstacle"} or {@code "robot 3"}. */
    public record Contact(double t, String with) implements Event {
    }

    /** A scripted fault: {@code robot} is -1 for a partition or heal. */
    public record Fault(double t, String kind, int robot) {
    }
}
