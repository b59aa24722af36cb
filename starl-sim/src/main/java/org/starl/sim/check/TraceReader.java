package org.starl.sim.check;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import org.starl.runtime.geom.BoxObstacle;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacle;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.PlanarPoint;
import org.starl.runtime.geom.PrismObstacle;
import org.starl.runtime.geom.RoundObstacle;

/**
 * Reads a trace (JSON Lines, the trace format of docs/simulator.md) into a {@link Trace}. Events it does not need are
 * skipped, as the format asks of readers. The lines and the header are read and checked by
 * {@link TraceLines} and {@link TraceHeader}; a field of the wrong type is a
 * {@link TraceFormatException} with its line, column and key.
 */
public final class TraceReader {
    /** Reads {@code file}. */
    public Trace read(Path file) throws TraceFormatException {
        try (TraceLines lines = TraceLines.open(file)) {
            return read(lines);
        } catch (IOException e) {
            throw new TraceFormatException(file.toString(), 0, "cannot read: " + e.getMessage());
        }
    }

    private Trace read(TraceLines lines) throws TraceFormatException {
        TraceHeader header = lines.header();
        Map<Integer, List<Trace.Event>> events = new TreeMap<>();
        for (TraceHeader.Robot robot : header.robots()) {
            events.put(robot.id(), new ArrayList<>());
        }
        double endS = 0;
        boolean ended = false;
        long lastLine = 1;
        TraceLines.Line line;
        while ((line = lines.next()) != null) {
            lastLine = line.number();
            Fields fields = new Fields(lines, line, line.node(), "");
            String ev = fields.text("ev");
            double t = line.node().has("t") ? fields.number("t") : endS;
            endS = Math.max(endS, t);
            ended = ev.equals("end");
            switch (ev) {
                case "pos" -> robotEvents(events, fields).add(new Trace.Position(t,
                        new ItemPosition(fields.number("x"), fields.number("y"), fields.number("z"))));
                case "reachavoid" -> robotEvents(events, fields).add(new Trace.Call(t, fields.point("target"),
                        obstacles(fields.array("unsafe"))));
                case "flags" -> robotEvents(events, fields).add(new Trace.Flags(t, fields.bool("active"),
                        fields.bool("done"), fields.bool("failed")));
                default -> {
                    // Other events (blocks, shared values, logs, plans, faults) do not bear on D1–A1.
                }
            }
        }
        List<Trace.RobotTrace> robots = new ArrayList<>();
        // In id order, as the checker reports them.
        List<TraceHeader.Robot> byId = new ArrayList<>(header.robots());
        byId.sort(Comparator.comparingInt(TraceHeader.Robot::id));
        for (TraceHeader.Robot h : byId) {
            robots.add(new Trace.RobotTrace(h.id(), h.platform(), h.qdMm(), h.dtS(), h.radiusMm(), h.dims(),
                    events.get(h.id())));
        }
        return new Trace(header.scenario(), robots, endS, new TraceCompleteness(ended, lastLine));
    }

    private static List<Trace.Event> robotEvents(Map<Integer, List<Trace.Event>> events, Fields fields)
            throws TraceFormatException {
        JsonNode robot = fields.node().get("robot");
        if (robot == null || !robot.isIntegralNumber()) {
            fields.integer("robot");
        }
        List<Trace.Event> list = robot.canConvertToInt() ? events.get(robot.asInt()) : null;
        if (list == null) {
            throw fields.error("robot", "robot " + robot + " is not in the header");
        }
        return list;
    }

    private static Obstacles obstacles(Fields list) throws TraceFormatException {
        List<Obstacle> obstacles = new ArrayList<>();
        for (int i = 0; i < list.node().size(); i++) {
            Fields o = list.item(i);
            String type = o.text("type");
            try {
                switch (type) {
                    case "box" -> obstacles.add(new BoxObstacle(o.triple("min"), o.triple("max")));
                    case "polygon" -> {
                        List<PlanarPoint> corners = new ArrayList<>();
                        Fields points = o.array("points");
                        for (int c = 0; c < points.node().size(); c++) {
                            JsonNode point = points.node().get(c);
                            if (!point.isArray() || point.size() != 2 || !point.get(0).isNumber()
                                    || !point.get(1).isNumber()) {
                                throw points.error("[" + c + "]", "a polygon point is [x, y]");
                            }
                            corners.add(new PlanarPoint(point.get(0).asDouble(), point.get(1).asDouble()));
                        }
                        // An unbounded prism's zmin and zmax are written as null.
                        obstacles.add(new PrismObstacle(corners, o.bound("zmin", Double.NEGATIVE_INFINITY),
                                o.bound("zmax", Double.POSITIVE_INFINITY)));
                    }
                    case "ball", "column" -> obstacles.add(new RoundObstacle(o.triple("center"), o.number("radiusMm"),
                            type.equals("column")));
                    default -> throw o.error("type", "unknown obstacle type '" + type + "'");
                }
            } catch (IllegalArgumentException e) {
                throw o.error("", "a malformed " + type + ": " + e.getMessage());
            }
        }
        return new Obstacles(obstacles);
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

        private JsonNode field(String key) throws TraceFormatException {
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

        /** A number, or {@code unbounded} where the field is null (how the writer spells an infinite bound). */
        double bound(String key, double unbounded) throws TraceFormatException {
            JsonNode value = node.get(key);
            if (value == null) {
                throw error("", "missing field '" + key + "'");
            }
            return value.isNull() ? unbounded : number(key);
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

        Fields array(String key) throws TraceFormatException {
            JsonNode value = field(key);
            if (!value.isArray()) {
                throw error(key, "must be an array");
            }
            return new Fields(lines, line, value, at(key));
        }

        /** Item {@code i} of this array, which must be an object. */
        Fields item(int i) throws TraceFormatException {
            JsonNode value = node.get(i);
            if (!value.isObject()) {
                throw error("[" + i + "]", "must be an object");
            }
            return new Fields(lines, line, value, at("[" + i + "]"));
        }

        ItemPosition point(String key) throws TraceFormatException {
            JsonNode value = field(key);
            if (!value.isObject()) {
                throw error(key, "a point is {\"x\", \"y\", \"z\"}");
            }
            Fields p = new Fields(lines, line, value, at(key));
            return new ItemPosition(p.number("x"), p.number("y"), p.number("z"));
        }

        ItemPosition triple(String key) throws TraceFormatException {
            JsonNode xyz = array(key).node();
            if (xyz.size() != 3 || !xyz.get(0).isNumber() || !xyz.get(1).isNumber() || !xyz.get(2).isNumber()) {
                throw error(key, "must be [x, y, z]");
            }
            return new ItemPosition(xyz.get(0).asDouble(), xyz.get(1).asDouble(), xyz.get(2).asDouble());
        }
    }
}
