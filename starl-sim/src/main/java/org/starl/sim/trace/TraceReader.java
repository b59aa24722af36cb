package org.starl.sim.trace;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.json.ObstacleJson;

/**
 * Reads a trace (JSON Lines, the trace format of docs/simulator.md) into a {@link TraceModel}:
 * the one reader of traces, behind the checker's {@code Trace} and the plots' and replay's
 * {@link RecordedRun}. The lines and the header are read and checked by {@link TraceLines} and
 * {@link TraceHeader}; obstacles by {@link ObstacleJson}; a field of the wrong type is a
 * {@link TraceFormatException} with its line, column and key. Events a reading does not need are
 * skipped, as the format asks of readers, so a trace is refused only for a field its reader uses.
 */
public final class TraceReader {

    /** What a reading decodes; what it skips stays empty in the model. */
    public enum Reading {
        /**
         * What the semantics checker judges: positions, flag changes and calls with their unsafe
         * sets. The world, plans, shared values, variables, contacts and faults are skipped.
         */
        CHECKED_EVENTS,
        /**
         * {@link #CHECKED_EVENTS} and the recorded program variables ({@code var} events): what the
         * robustness values of a trace measure ({@code org.starl.sim.check.Robustness}).
         */
        CHECKED_EVENTS_AND_VARIABLES,
        /**
         * What the plots, the replay and the view draw: the world and every robot event, the calls
         * without their unsafe sets, the faults and the end's reason.
         */
        RECORDED_RUN
    }

    /** Reads {@code file} for {@code reading}. */
    public TraceModel read(Path file, Reading reading) throws TraceFormatException {
        try (TraceLines lines = TraceLines.open(file)) {
            return new Builder(lines, reading).read();
        } catch (IOException e) {
            throw new TraceFormatException(file.toString(), 0, "cannot read: " + e.getMessage());
        }
    }

    /** The state of one reading. */
    private static final class Builder {
        private final TraceLines lines;
        private final boolean checked;
        private final boolean variables;
        private final Map<Integer, List<TraceModel.Event>> events = new TreeMap<>();
        private final List<TraceModel.Fault> faults = new ArrayList<>();
        private TraceModel.World world = TraceModel.World.NONE;
        private double endS;
        private String endReason = "";
        private boolean ended;
        private long lastLine = 1;

        Builder(TraceLines lines, Reading reading) {
            this.lines = lines;
            this.checked = reading != Reading.RECORDED_RUN;
            this.variables = reading != Reading.CHECKED_EVENTS;
        }

        TraceModel read() throws TraceFormatException {
            TraceHeader header = lines.header();
            for (TraceHeader.Robot robot : header.robots()) {
                events.put(robot.id(), new ArrayList<>());
            }
            TraceLines.Line line;
            while ((line = lines.next()) != null) {
                lastLine = line.number();
                event(new Fields(lines, line, line.node(), ""));
            }
            List<TraceModel.RobotEvents> robots = new ArrayList<>();
            // In id order, as the checker reports them and the plots colour them.
            List<TraceHeader.Robot> byId = new ArrayList<>(header.robots());
            byId.sort(Comparator.comparingInt(TraceHeader.Robot::id));
            for (TraceHeader.Robot robot : byId) {
                robots.add(new TraceModel.RobotEvents(robot, events.get(robot.id())));
            }
            return new TraceModel(header, world, List.copyOf(robots), List.copyOf(faults), endS, endReason,
                    new TraceCompleteness(ended, lastLine));
        }

        private void event(Fields line) throws TraceFormatException {
            JsonNode n = line.node();
            String ev = line.text("ev");
            double t = n.has("t") ? line.number("t") : endS;
            endS = Math.max(endS, t);
            ended = ev.equals("end");
            switch (ev) {
                case "pos" -> robot(line).add(new TraceModel.Pose(t,
                        new ItemPosition(line.number("x"), line.number("y"), line.number("z")), n.path("yaw").asDouble(0)));
                case "reachavoid" -> robot(line).add(new TraceModel.Call(t, line.point("target"),
                        checked ? ObstacleJson.TRACE.list(line.field("unsafe"), "unsafe", line::error) : Obstacles.NONE));
                case "flags" -> robot(line).add(new TraceModel.Flags(t, line.bool("active"), line.bool("done"),
                        line.bool("failed")));
                case "stopped" -> robot(line).add(new TraceModel.Stopped(t, n.path("reason").asText("")));
                case "end" -> endReason = n.path("reason").asText("");
                case "var" -> {
                    if (variables) {
                        variable(t, line);
                    }
                }
                default -> {
                    if (!checked) {
                        recorded(ev, t, line);
                    }
                    // Other events (blocks, logs, give-ups) are drawn by no reader.
                }
            }
        }

        /** The events only the plots and the replay read. */
        private void recorded(String ev, double t, Fields line) throws TraceFormatException {
            JsonNode n = line.node();
            switch (ev) {
                case "world" -> {
                    ItemPosition min = line.triple("min");
                    ItemPosition max = line.triple("max");
                    // A world written without obstacles (or with null for none) has none.
                    Obstacles obstacles = n.hasNonNull("obstacles")
                            ? ObstacleJson.TRACE.list(n.get("obstacles"), "obstacles", line::error) : Obstacles.NONE;
                    List<ItemPosition> waypoints = new ArrayList<>();
                    for (int i = 0; i < n.path("waypoints").size(); i++) {
                        waypoints.add(line.triple(n.path("waypoints").get(i), "waypoints[" + i + "]"));
                    }
                    world = new TraceModel.World(min, max, obstacles, List.copyOf(waypoints));
                }
                case "plan" -> {
                    List<ItemPosition> path = new ArrayList<>();
                    for (int i = 0; i < n.path("waypoints").size(); i++) {
                        path.add(line.point(n.path("waypoints").get(i), "waypoints[" + i + "]"));
                    }
                    robot(line).add(new TraceModel.Plan(t, List.copyOf(path)));
                }
                case "shared" -> robot(line).add(new TraceModel.SharedValue(t, n.path("name").asText(),
                        n.path("owner").asInt(-1), n.path("value").toString()));
                case "contact" -> robot(line).add(new TraceModel.Contact(t, n.path("with").asText("?")));
                case "fault" -> faults.add(new TraceModel.Fault(t, n.path("kind").asText(), n.path("robot").asInt(-1)));
                default -> {
                    // Readers ignore what they do not draw (the trace format says so).
                }
            }
        }

        private void variable(double t, Fields line) throws TraceFormatException {
            String name = line.text("name");
            if (!line.node().has("value")) {
                throw line.error("", "missing field 'value'");
            }
            robot(line).add(new TraceModel.VariableValue(t, name, line.node().get("value")));
        }

        private List<TraceModel.Event> robot(Fields line) throws TraceFormatException {
            JsonNode robot = line.node().get("robot");
            if (robot == null || !robot.isIntegralNumber()) {
                line.integer("robot");
            }
            List<TraceModel.Event> list = robot.canConvertToInt() ? events.get(robot.asInt()) : null;
            if (list == null) {
                throw line.error("robot", "robot " + robot + " is not in the header");
            }
            return list;
        }
    }

    /** Typed access to the fields of one object of a line (at {@code path} in it), with errors at the field. */
    private record Fields(TraceLines lines, TraceLines.Line line, JsonNode node, String path) {
        /** An error at {@code key} of this object ("" for the object, "[i]" for an item of this array). */
        TraceFormatException error(String key, String message) {
            return lines.error(line, at(key), message);
        }

        private String at(String key) {
            return key.isEmpty() ? path : key.startsWith("[") || path.isEmpty() ? path + key : path + "." + key;
        }

        JsonNode field(String key) throws TraceFormatException {
            JsonNode value = node.get(key);
            if (value == null || value.isNull()) {
                throw error("", "missing field '" + key + "'");
            }
            return value;
        }

        String text(String key) throws TraceFormatException {
            JsonNode value = field(key);
            if (!value.isTextual()) {
                throw error(key, "must be a string");
            }
            return value.asText();
        }

        double number(String key) throws TraceFormatException {
            JsonNode value = field(key);
            if (!value.isNumber()) {
                throw error(key, "must be a number");
            }
            return value.asDouble();
        }

        int integer(String key) throws TraceFormatException {
            JsonNode value = field(key);
            if (!value.isIntegralNumber() || !value.canConvertToInt()) {
                throw error(key, "must be an integer");
            }
            return value.asInt();
        }

        boolean bool(String key) throws TraceFormatException {
            JsonNode value = field(key);
            if (!value.isBoolean()) {
                throw error(key, "must be true or false");
            }
            return value.asBoolean();
        }

        ItemPosition point(String key) throws TraceFormatException {
            return point(field(key), at(key));
        }

        /** The point {@code {"x", "y", "z"}} {@code value}, at {@code keyPath} of the line. */
        ItemPosition point(JsonNode value, String keyPath) throws TraceFormatException {
            if (value == null || !value.isObject()) {
                throw lines.error(line, keyPath, "a point is {\"x\", \"y\", \"z\"}");
            }
            Fields p = new Fields(lines, line, value, keyPath);
            return new ItemPosition(p.number("x"), p.number("y"), p.number("z"));
        }

        /** The point {@code [x, y, z]} at {@code key}. */
        ItemPosition triple(String key) throws TraceFormatException {
            return triple(node.get(key), at(key));
        }

        /** The point {@code [x, y, z]} {@code xyz}, at {@code keyPath} of the line. */
        ItemPosition triple(JsonNode xyz, String keyPath) throws TraceFormatException {
            if (xyz == null || !xyz.isArray() || xyz.size() != 3 || !xyz.get(0).isNumber() || !xyz.get(1).isNumber()
                    || !xyz.get(2).isNumber()) {
                throw lines.error(line, keyPath, "a point is [x, y, z]");
            }
            return new ItemPosition(xyz.get(0).asDouble(), xyz.get(1).asDouble(), xyz.get(2).asDouble());
        }
    }
}
