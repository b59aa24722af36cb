package org.starl.sim.trace;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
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
import org.starl.sim.check.TraceCompleteness;
import org.starl.sim.check.TraceFormatException;
import org.starl.sim.check.TraceHeader;
import org.starl.sim.check.TraceLines;

/**
 * Reads a trace into a {@link RecordedRun}: every event the plots and the replay draw.
 * Unknown events are skipped (as the trace format, docs/simulator.md, asks). The lines and the
 * header are read and checked by {@link TraceLines} and {@link TraceHeader}, as for the checker; a
 * malformed field is a {@link TraceFormatException} naming the line, the column and the key.
 */
public final class RecordedRunReader {
    private static final ItemPosition ORIGIN = new ItemPosition(0, 0, 0);

    /** Reads {@code file}. */
    public RecordedRun read(Path file) throws TraceFormatException {
        try (TraceLines lines = TraceLines.open(file)) {
            return new Builder(lines).read();
        } catch (IOException e) {
            throw new TraceFormatException(file.toString(), 0, "cannot read: " + e.getMessage());
        }
    }

    /** The state of one reading. */
    private static final class Builder {
        final TraceLines lines;
        final Map<Integer, RecordedRun.Robot> robots = new TreeMap<>();
        final List<RecordedRun.Fault> faults = new ArrayList<>();
        ItemPosition min = ORIGIN;
        ItemPosition max = ORIGIN;
        Obstacles obstacles = Obstacles.NONE;
        List<ItemPosition> waypoints = List.of();
        double endS;
        String endReason = "";
        boolean ended;
        long lastLine = 1;
        TraceLines.Line line;

        Builder(TraceLines lines) {
            this.lines = lines;
        }

        RecordedRun read() throws TraceFormatException {
            TraceHeader header = lines.header();
            for (TraceHeader.Robot r : header.robots()) {
                robots.put(r.id(), new RecordedRun.Robot(r.id(), r.platform(), r.radiusMm(), r.dims(), new ArrayList<>(),
                        new ArrayList<>(), new ArrayList<>(), new ArrayList<>(), new ArrayList<>(), new ArrayList<>(),
                        new ArrayList<>()));
            }
            while ((line = lines.next()) != null) {
                lastLine = line.number();
                ended = false;
                event(line.node());
            }
            return new RecordedRun(header.scenario(), header.seed(), min, max, obstacles, waypoints,
                    List.copyOf(robots.values()), faults, endS, endReason, new TraceCompleteness(ended, lastLine));
        }

        private void event(JsonNode n) throws TraceFormatException {
            String ev = n.path("ev").asText("");
            double t = n.has("t") ? number(n, "t", "t") : endS;
            endS = Math.max(endS, t);
            switch (ev) {
                case "world" -> {
                    min = triple(n.get("min"), "min");
                    max = triple(n.get("max"), "max");
                    obstacles = obstacles(n.path("obstacles"));
                    List<ItemPosition> points = new ArrayList<>();
                    for (int i = 0; i < n.path("waypoints").size(); i++) {
                        points.add(triple(n.path("waypoints").get(i), "waypoints[" + i + "]"));
                    }
                    waypoints = List.copyOf(points);
                }
                case "pos" -> robot(n).poses().add(new RecordedRun.Sample(t, number(n, "x", "x"), number(n, "y", "y"),
                        number(n, "z", "z"), n.path("yaw").asDouble(0)));
                case "reachavoid" -> robot(n).calls().add(new RecordedRun.Call(t, point(n.get("target"), "target")));
                case "flags" -> robot(n).flags().add(new RecordedRun.FlagChange(t, n.path("active").asBoolean(),
                        n.path("done").asBoolean(), n.path("failed").asBoolean()));
                case "plan" -> {
                    List<ItemPosition> path = new ArrayList<>();
                    for (int i = 0; i < n.path("waypoints").size(); i++) {
                        path.add(point(n.path("waypoints").get(i), "waypoints[" + i + "]"));
                    }
                    robot(n).plans().add(new RecordedRun.Plan(t, List.copyOf(path)));
                }
                case "shared" -> robot(n).shared().add(new RecordedRun.SharedValue(t, n.path("name").asText(),
                        n.path("owner").asInt(-1), n.path("value").toString()));
                case "var" -> {
                    JsonNode name = n.get("name");
                    if (name == null || !name.isTextual()) {
                        throw error(name == null ? "" : "name", name == null ? "missing field 'name'" : "must be a string");
                    }
                    if (!n.has("value")) {
                        throw error("", "missing field 'value'");
                    }
                    robot(n).variables().add(new RecordedRun.VariableValue(t, name.asText(), n.get("value")));
                }
                case "contact" -> robot(n).contacts().add(new RecordedRun.Contact(t, n.path("with").asText("?")));
                case "fault" -> faults.add(new RecordedRun.Fault(t, n.path("kind").asText(), n.path("robot").asInt(-1)));
                case "end" -> {
                    endReason = n.path("reason").asText("");
                    ended = true;
                }
                default -> {
                    // Readers ignore what they do not draw (the trace format says so).
                }
            }
        }

        private RecordedRun.Robot robot(JsonNode n) throws TraceFormatException {
            JsonNode id = n.path("robot");
            RecordedRun.Robot robot = id.canConvertToInt() && id.isIntegralNumber() ? robots.get(id.asInt()) : null;
            if (robot == null) {
                throw error("robot", "robot " + id + " is not in the header");
            }
            return robot;
        }

        /** The number at {@code key} of {@code n}, which is at {@code path} in the line. */
        private double number(JsonNode n, String key, String path) throws TraceFormatException {
            JsonNode value = n.get(key);
            if (value == null || value.isNull()) {
                throw error(parent(path), "missing field '" + key + "'");
            }
            if (!value.isNumber()) {
                throw error(path, "must be a number");
            }
            return value.asDouble();
        }

        private ItemPosition point(JsonNode n, String path) throws TraceFormatException {
            if (n == null || !n.isObject()) {
                throw error(path, "a point is {\"x\", \"y\", \"z\"}");
            }
            return new ItemPosition(number(n, "x", path + ".x"), number(n, "y", path + ".y"), number(n, "z", path + ".z"));
        }

        private ItemPosition triple(JsonNode n, String path) throws TraceFormatException {
            if (n == null || !n.isArray() || n.size() != 3 || !n.get(0).isNumber() || !n.get(1).isNumber()
                    || !n.get(2).isNumber()) {
                throw error(path, "a point is [x, y, z]");
            }
            return new ItemPosition(n.get(0).asDouble(), n.get(1).asDouble(), n.get(2).asDouble());
        }

        private Obstacles obstacles(JsonNode items) throws TraceFormatException {
            List<Obstacle> list = new ArrayList<>();
            for (int i = 0; i < items.size(); i++) {
                JsonNode o = items.get(i);
                String at = "obstacles[" + i + "]";
                String type = o.path("type").asText();
                try {
                    switch (type) {
                        case "box" -> list.add(new BoxObstacle(triple(o.get("min"), at + ".min"),
                                triple(o.get("max"), at + ".max")));
                        case "polygon" -> {
                            List<PlanarPoint> corners = new ArrayList<>();
                            JsonNode points = o.path("points");
                            for (int c = 0; c < points.size(); c++) {
                                JsonNode xy = points.get(c);
                                if (!xy.isArray() || xy.size() != 2 || !xy.get(0).isNumber() || !xy.get(1).isNumber()) {
                                    throw error(at + ".points[" + c + "]", "a polygon point is [x, y]");
                                }
                                corners.add(new PlanarPoint(xy.get(0).asDouble(), xy.get(1).asDouble()));
                            }
                            // An unbounded prism's zmin and zmax are written as null.
                            list.add(new PrismObstacle(corners, bound(o, "zmin", at, Double.NEGATIVE_INFINITY),
                                    bound(o, "zmax", at, Double.POSITIVE_INFINITY)));
                        }
                        case "ball", "column" -> list.add(new RoundObstacle(triple(o.get("center"), at + ".center"),
                                number(o, "radiusMm", at + ".radiusMm"), type.equals("column")));
                        default -> throw error(at + ".type", "unknown obstacle type '" + type + "'");
                    }
                } catch (IllegalArgumentException e) {
                    throw error(at, "a malformed " + type + ": " + e.getMessage());
                }
            }
            return new Obstacles(list);
        }

        private double bound(JsonNode n, String key, String path, double unbounded) throws TraceFormatException {
            JsonNode value = n.get(key);
            return value == null || value.isNull() ? unbounded : number(n, key, path + "." + key);
        }

        private static String parent(String path) {
            int cut = Math.max(path.lastIndexOf('.'), path.lastIndexOf('['));
            return cut < 0 ? "" : path.substring(0, cut);
        }

        private TraceFormatException error(String path, String message) {
            return lines.error(line, path, message);
        }
    }
}
