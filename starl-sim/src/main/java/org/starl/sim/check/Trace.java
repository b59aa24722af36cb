package org.starl.sim.check;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.sim.trace.TraceCompleteness;
import org.starl.sim.trace.TraceFormatException;
import org.starl.sim.trace.TraceHeader;
import org.starl.sim.trace.TraceModel;
import org.starl.sim.trace.TraceReader;

/**
 * A trace as the checker needs it: per robot, its parameters and the changes of
 * {@code currentPos}, the calls, the flags and the program's stop, in time order; {@code endS} is the time of the
 * last line; {@code completeness} says whether the trace has its end line; {@code endReason} is
 * the end line's reason ({@code until}, {@code allDone}, {@code interrupted}; "" without one). It
 * is the projection of a {@link TraceModel} that {@link TraceReader} reads for
 * {@link TraceReader.Reading#CHECKED_EVENTS} (or, with each robot's last recorded variable values
 * for the robustness values, {@link TraceReader.Reading#CHECKED_EVENTS_AND_VARIABLES}).
 */
public record Trace(String scenario, List<RobotTrace> robots, double endS, TraceCompleteness completeness,
                    String endReason) {

    /** A complete trace that ended at its time limit (tests make them). */
    public Trace(String scenario, List<RobotTrace> robots, double endS) {
        this(scenario, robots, endS, new TraceCompleteness(true, 0), "until");
    }

    /** Reads the trace {@code file} for the checker. */
    public static Trace read(Path file) throws TraceFormatException {
        return project(new TraceReader().read(file, TraceReader.Reading.CHECKED_EVENTS), true);
    }

    /**
     * Reads the trace {@code file} for the checker and the robustness values: as {@link #read},
     * and each robot's last value of every variable the trace records ({@link RobotTrace#variables}).
     */
    public static Trace readWithVariables(Path file) throws TraceFormatException {
        return project(new TraceReader().read(file, TraceReader.Reading.CHECKED_EVENTS_AND_VARIABLES), true);
    }

    /** What the checker judges of {@code trace}: its robots in id order, each with its positions, calls and flags. */
    public static Trace of(TraceModel trace) {
        return project(trace, false);
    }

    /**
     * The projection; with {@code consume}, each of the model's events is dropped once projected,
     * so that reading a large trace holds little more than one copy of its events at a time.
     */
    private static Trace project(TraceModel trace, boolean consume) {
        List<RobotTrace> robots = new ArrayList<>();
        for (TraceModel.RobotEvents events : trace.robots()) {
            List<Event> checked = new ArrayList<>();
            Map<String, LastValue> variables = new TreeMap<>();
            List<TraceModel.Event> list = events.events();
            for (int i = 0; i < list.size(); i++) {
                TraceModel.Event event = list.get(i);
                if (consume) {
                    list.set(i, null);
                }
                if (event instanceof TraceModel.Pose p) {
                    checked.add(new Position(p.t(), p.position()));
                } else if (event instanceof TraceModel.Call c) {
                    checked.add(new Call(c.t(), c.target(), c.unsafe()));
                } else if (event instanceof TraceModel.Flags f) {
                    checked.add(new Flags(f.t(), f.active(), f.done(), f.failed()));
                } else if (event instanceof TraceModel.Stopped s) {
                    checked.add(new Stopped(s.t()));
                } else if (event instanceof TraceModel.VariableValue v) {
                    // Events are in time order: the last one seen is the final value.
                    variables.put(v.name(), LastValue.of(v));
                }
            }
            TraceHeader.Robot r = events.robot();
            robots.add(new RobotTrace(r.id(), r.platform(), r.qdMm(), r.dtS(), r.radiusMm(), r.dims(), checked,
                    Collections.unmodifiableMap(variables)));
        }
        return new Trace(trace.header().scenario(), robots, trace.endS(), trace.completeness(), trace.endReason());
    }

    /**
     * One robot's parameters (from the header) and its events.
     *
     * @param radiusMm the robot's body radius, for the gaps between robots ({@link RobotGaps})
     * @param dims      2 for a ground robot (distances in the plane), 3 for an aerial one
     * @param variables the last recorded value of each program variable the trace records for this
     *                  robot, by name; empty unless read with {@link #readWithVariables}
     */
    public record RobotTrace(int id, String platform, double qdMm, double dtS, double radiusMm, int dims,
                             List<Event> events, Map<String, LastValue> variables) {

        /** A robot without recorded variables (tests make them). */
        public RobotTrace(int id, String platform, double qdMm, double dtS, double radiusMm, int dims,
                          List<Event> events) {
            this(id, platform, qdMm, dtS, radiusMm, dims, events, Map.of());
        }
    }

    /**
     * The last value of a recorded variable: from {@code t} on, {@code json} (as the trace writes
     * it); {@code number} is its value as a number (a boolean is 1 or 0), NaN for any other value.
     */
    public record LastValue(double t, String json, double number) {
        static LastValue of(TraceModel.VariableValue v) {
            double number = v.value().isNumber() ? v.value().asDouble()
                    : v.value().isBoolean() ? (v.value().asBoolean() ? 1 : 0) : Double.NaN;
            return new LastValue(v.t(), v.value().toString(), number);
        }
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

    /**
     * The robot's program stopped for good (a run-time error, or the robot was stopped): its
     * controller sets no flag after this, so its last call's segment ends here.
     */
    public record Stopped(double t) implements Event {
    }
}
