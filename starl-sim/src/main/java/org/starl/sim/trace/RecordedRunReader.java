package org.starl.sim.trace;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.BufferedReader;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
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
import org.starl.sim.check.TraceFormatException;

/**
 * Reads a trace into a {@link RecordedRun}: every event the plots and the replay draw.
 * Unknown events are skipped (as the trace format, docs/simulator.md, asks); a line that is not JSON, a missing header or a
 * malformed field is a {@link TraceFormatException} naming the line.
 */
public final class RecordedRunReader {
    private static final ItemPosition ORIGIN = new ItemPosition(0, 0, 0);
    private final ObjectMapper mapper = new ObjectMapper();

    /** Reads {@code file}. */
    public RecordedRun read(Path file) throws TraceFormatException {
        String name = file.toString();
        try (BufferedReader in = Files.newBufferedReader(file, StandardCharsets.UTF_8)) {
            return new Builder(name).read(in);
        } catch (NoSuchFileException e) {
            throw new TraceFormatException(name, 0, "no such file");
        } catch (IOException e) {
            throw new TraceFormatException(name, 0, "cannot read: " + e.getMessage());
        }
    }

    /** The state of one reading. */
    private final class Builder {
        final String file;
        final Map<Integer, RecordedRun.Robot> robots = new TreeMap<>();
        final List<RecordedRun.Fault> faults = new ArrayList<>();
        String scenario;
        long seed;
        ItemPosition min = ORIGIN;
        ItemPosition max = ORIGIN;
        Obstacles obstacles = Obstacles.NONE;
        List<ItemPosition> waypoints = List.of();
        double endS;
        String endReason = "";
        long number;

        Builder(String file) {
            this.file = file;
        }

        RecordedRun read(BufferedReader in) throws IOException, TraceFormatException {
            String text;
            while ((text = in.readLine()) != null) {
                number++;
                if (!text.isBlank()) {
                    line(parse(text));
                }
            }
            if (scenario == null) {
                throw error("empty trace: no header line");
            }
            return new RecordedRun(scenario, seed, min, max, obstacles, waypoints, List.copyOf(robots.values()),
                    faults, endS, endReason);
        }

        private JsonNode parse(String text) throws TraceFormatException {
            try {
                JsonNode node = mapper.readTree(text);
                if (node == null || !node.isObject()) {
                    throw error("not a JSON object");
                }
                return node;
            } catch (JsonProcessingException e) {
                throw error("not a JSON object: " + e.getOriginalMessage());
            }
        }

        private void line(JsonNode n) throws TraceFormatException {
            String ev = n.path("ev").asText("");
            if (scenario == null) {
                if (!ev.equals("meta")) {
                    throw error("the first line must be the header {\"ev\": \"meta\", ...}");
                }
                header(n);
                return;
            }
            double t = n.has("t") ? number(n, "t") : endS;
            endS = Math.max(endS, t);
            switch (ev) {
                case "world" -> {
                    min = triple(n.get("min"));
                    max = triple(n.get("max"));
                    obstacles = obstacles(n.path("obstacles"));
                    List<ItemPosition> points = new ArrayList<>();
                    for (JsonNode p : n.path("waypoints")) {
                        points.add(triple(p));
                    }
                    waypoints = List.copyOf(points);
                }
                case "pos" -> robot(n).poses().add(new RecordedRun.Sample(t, number(n, "x"), number(n, "y"),
                        number(n, "z"), n.path("yaw").asDouble(0)));
                case "reachavoid" -> robot(n).calls().add(new RecordedRun.Call(t, point(n.get("target"))));
                case "flags" -> robot(n).flags().add(new RecordedRun.FlagChange(t, n.path("active").asBoolean(),
                        n.path("done").asBoolean(), n.path("failed").asBoolean()));
                case "plan" -> {
                    List<ItemPosition> path = new ArrayList<>();
                    for (JsonNode p : n.path("waypoints")) {
                        path.add(point(p));
                    }
                    robot(n).plans().add(new RecordedRun.Plan(t, List.copyOf(path)));
                }
                case "shared" -> robot(n).shared().add(new RecordedRun.SharedValue(t, n.path("name").asText(),
                        n.path("owner").asInt(-1), n.path("value").toString()));
                case "contact" -> robot(n).contacts().add(new RecordedRun.Contact(t, n.path("with").asText("?")));
                case "fault" -> faults.add(new RecordedRun.Fault(t, n.path("kind").asText(), n.path("robot").asInt(-1)));
                case "end" -> endReason = n.path("reason").asText("");
                default -> {
                    // Readers ignore what they do not draw (the trace format says so).
                }
            }
        }

        private void header(JsonNode n) throws TraceFormatException {
            scenario = n.path("scenario").asText("");
            seed = n.path("seed").asLong(0);
            for (JsonNode r : n.path("robots")) {
                if (!r.path("id").isIntegralNumber()) {
                    throw error("a robot of the header has no integer 'id'");
                }
                int id = r.get("id").asInt();
                robots.put(id, new RecordedRun.Robot(id, r.path("platform").asText("?"), r.path("radiusMm").asDouble(150),
                        r.path("dims").asInt(2), new ArrayList<>(), new ArrayList<>(), new ArrayList<>(),
                        new ArrayList<>(), new ArrayList<>(), new ArrayList<>()));
            }
        }

        private RecordedRun.Robot robot(JsonNode n) throws TraceFormatException {
            RecordedRun.Robot robot = robots.get(n.path("robot").asInt(-1));
            if (robot == null) {
                throw error("robot " + n.path("robot") + " is not in the header");
            }
            return robot;
        }

        private double number(JsonNode n, String key) throws TraceFormatException {
            JsonNode value = n.get(key);
            if (value == null || !value.isNumber()) {
                throw error("'" + key + "' must be a number");
            }
            return value.asDouble();
        }

        private ItemPosition point(JsonNode n) throws TraceFormatException {
            if (n == null || !n.isObject()) {
                throw error("a point is {\"x\", \"y\", \"z\"}");
            }
            return new ItemPosition(number(n, "x"), number(n, "y"), number(n, "z"));
        }

        private ItemPosition triple(JsonNode n) throws TraceFormatException {
            if (n == null || !n.isArray() || n.size() != 3) {
                throw error("a point is [x, y, z]");
            }
            return new ItemPosition(n.get(0).asDouble(), n.get(1).asDouble(), n.get(2).asDouble());
        }

        private Obstacles obstacles(JsonNode items) throws TraceFormatException {
            List<Obstacle> list = new ArrayList<>();
            for (JsonNode o : items) {
                String type = o.path("type").asText();
                try {
                    switch (type) {
                        case "box" -> list.add(new BoxObstacle(triple(o.get("min")), triple(o.get("max"))));
                        case "polygon" -> {
                            List<PlanarPoint> corners = new ArrayList<>();
                            for (JsonNode c : o.path("points")) {
                                corners.add(new PlanarPoint(c.path(0).asDouble(), c.path(1).asDouble()));
                            }
                            // An unbounded prism's zmin and zmax are written as null.
                            list.add(new PrismObstacle(corners, bound(o, "zmin", Double.NEGATIVE_INFINITY),
                                    bound(o, "zmax", Double.POSITIVE_INFINITY)));
                        }
                        case "ball", "column" -> list.add(new RoundObstacle(triple(o.get("center")),
                                number(o, "radiusMm"), type.equals("column")));
                        default -> throw error("unknown obstacle type '" + type + "'");
                    }
                } catch (IllegalArgumentException e) {
                    throw error("a malformed " + type + ": " + e.getMessage());
                }
            }
            return new Obstacles(list);
        }

        private double bound(JsonNode n, String key, double unbounded) throws TraceFormatException {
            JsonNode value = n.get(key);
            return value == null || value.isNull() ? unbounded : number(n, key);
        }

        private TraceFormatException error(String message) {
            return new TraceFormatException(file, number, message);
        }
    }
}
