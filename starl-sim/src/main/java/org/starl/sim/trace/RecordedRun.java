package org.starl.sim.trace;

import com.fasterxml.jackson.databind.JsonNode;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;

/**
 * A whole recorded run as the plots and the replay need it: the world (from the {@code world}
 * event; empty bounds and no obstacles for traces without one) and, per robot, every pose,
 * call, flag change, plan, shared value, recorded variable's value and contact, in time order: the projection of a {@link TraceModel} that
 * {@link TraceReader} reads for {@link TraceReader.Reading#RECORDED_RUN}.
 * {@code endReason} is "" and {@code completeness} says so if the trace has no end line.
 */
public record RecordedRun(String scenario, long seed, ItemPosition worldMin, ItemPosition worldMax,
                          Obstacles obstacles, List<ItemPosition> waypoints, List<Robot> robots, List<Fault> faults,
                          double endS, String endReason, TraceCompleteness completeness) {

    /** Reads the trace {@code file} for the plots and the replay. */
    public static RecordedRun read(Path file) throws TraceFormatException {
        return project(new TraceReader().read(file, TraceReader.Reading.RECORDED_RUN), true);
    }

    /** The run recorded in {@code trace}, its robots in id order and each kind of event in time order. */
    public static RecordedRun of(TraceModel trace) {
        return project(trace, false);
    }

    /**
     * The projection; with {@code consume}, each of the model's events is dropped once projected,
     * so that reading a large trace holds little more than one copy of its events at a time.
     */
    private static RecordedRun project(TraceModel trace, boolean consume) {
        List<Robot> robots = new ArrayList<>();
        for (TraceModel.RobotEvents events : trace.robots()) {
            TraceHeader.Robot r = events.robot();
            Robot robot = new Robot(r.id(), r.platform(), r.radiusMm(), r.dims(), new ArrayList<>(), new ArrayList<>(),
                    new ArrayList<>(), new ArrayList<>(), new ArrayList<>(), new ArrayList<>(), new ArrayList<>());
            List<TraceModel.Event> list = events.events();
            for (int i = 0; i < list.size(); i++) {
                TraceModel.Event event = list.get(i);
                if (consume) {
                    list.set(i, null);
                }
                if (event instanceof TraceModel.Pose p) {
                    robot.poses().add(new Sample(p.t(), p.position().x(), p.position().y(), p.position().z(), p.yaw()));
                } else if (event instanceof TraceModel.Call c) {
                    robot.calls().add(new Call(c.t(), c.target()));
                } else if (event instanceof TraceModel.Flags f) {
                    robot.flags().add(new FlagChange(f.t(), f.active(), f.done(), f.failed()));
                } else if (event instanceof TraceModel.Plan p) {
                    robot.plans().add(new Plan(p.t(), p.waypoints()));
                } else if (event instanceof TraceModel.SharedValue v) {
                    robot.shared().add(new SharedValue(v.t(), v.name(), v.owner(), v.value()));
                } else if (event instanceof TraceModel.VariableValue v) {
                    robot.variables().add(new VariableValue(v.t(), v.name(), v.value()));
                } else if (event instanceof TraceModel.Contact c) {
                    robot.contacts().add(new Contact(c.t(), c.with()));
                }
            }
            robots.add(robot);
        }
        List<Fault> faults = new ArrayList<>();
        for (TraceModel.Fault f : trace.faults()) {
            faults.add(new Fault(f.t(), f.kind(), f.robot()));
        }
        TraceModel.World world = trace.world();
        return new RecordedRun(trace.header().scenario(), trace.header().seed(), world.min(), world.max(),
                world.obstacles(), world.waypoints(), List.copyOf(robots), faults, trace.endS(), trace.endReason(),
                trace.completeness());
    }

    /** One robot: its header and its events. */
    public record Robot(int id, String platform, double radiusMm, int dims, List<Sample> poses, List<Call> calls,
                        List<FlagChange> flags, List<Plan> plans, List<SharedValue> shared, List<Contact> contacts,
                        List<VariableValue> variables) {
        /** True for an aerial platform (the header's {@code dims} is 3). */
        public boolean aerial() {
            return dims == 3;
        }
    }

    /** {@code currentPos} at {@code t}: millimetres and radians. */
    public record Sample(double t, double x, double y, double z, double yaw) {
    }

    /** A {@code doReachAvoid} call completed at {@code t}. */
    public record Call(double t, ItemPosition target) {
    }

    /** The control flags became these at {@code t}. */
    public record FlagChange(double t, boolean active, boolean done, boolean failed) {
    }

    /** The planner found {@code waypoints} at {@code t}. */
    public record Plan(double t, List<ItemPosition> waypoints) {
    }

    /** A shared variable's value (as JSON text) at a robot changed at {@code t}. */
    public record SharedValue(double t, String name, int owner, String value) {
    }

    /**
     * A recorded program variable has {@code value} from {@code t} on (the trace's {@code var}
     * event): a number, a boolean, a text (an enum value's name among them), a position or a list.
     */
    public record VariableValue(double t, String name, JsonNode value) {
        /** The value as the view shows it: a text without its quotes, anything else as JSON. */
        public String text() {
            return value.isTextual() ? value.asText() : value.toString();
        }
    }

    /** The robot touched something at {@code t}: {@code "wall"}, {@code "obstacle"} or {@code "robot 3"}. */
    public record Contact(double t, String with) {
    }

    /** A scripted fault: {@code robot} is -1 for a partition or heal. */
    public record Fault(double t, String kind, int robot) {
    }
}
