package org.starl.sim.check;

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

/**
 * Reads a trace (JSON Lines, the trace format of docs/simulator.md) into a {@link Trace}. Events it does not need are
 * skipped, as the format asks of readers; a line that is not JSON, a header that is missing
 * or a field of the wrong type is a {@link TraceFormatException} with its line number.
 */
public final class TraceReader {
    private final ObjectMapper mapper = new ObjectMapper();

    /** Reads {@code file}. */
    public Trace read(Path file) throws TraceFormatException {
        String name = file.toString();
        try (BufferedReader in = Files.newBufferedReader(file, StandardCharsets.UTF_8)) {
            return read(name, in);
        } catch (NoSuchFileException e) {
            throw new TraceFormatException(name, 0, "no such file");
        } catch (IOException e) {
            throw new TraceFormatException(name, 0, "cannot read: " + e.getMessage());
        }
    }

    private Trace read(String file, BufferedReader in) throws IOException, TraceFormatException {
        Map<Integer, Header> headers = new TreeMap<>();
        Map<Integer, List<Trace.Event>> events = new TreeMap<>();
        String scenario = null;
        double endS = 0;
        long number = 0;
        String text;
        while ((text = in.readLine()) != null) {
            number++;
            if (text.isBlank()) {
                continue;
            }
            JsonNode line;
            try {
                line = mapper.readTree(text);
            } catch (JsonProcessingException e) {
                throw new TraceFormatException(file, number, "not a JSON object: " + e.getOriginalMessage());
            }
            if (line == null || !line.isObject()) {
                throw new TraceFormatException(file, number, "not a JSON object");
            }
            Fields fields = new Fields(file, number, line);
            String ev = fields.text("ev");
            if (number == 1 || scenario == null) {
                if (!ev.equals("meta")) {
                    throw new TraceFormatException(file, number, "the first line must be the header {\"ev\": \"meta\", ...}");
                }
                scenario = fields.text("scenario");
                for (JsonNode robot : fields.array("robots")) {
                    Fields r = new Fields(file, number, robot);
                    headers.put(r.integer("id"), new Header(r.text("platform"), r.number("qdMm"), r.number("dtS"),
                            r.number("radiusMm"), r.integer("dims")));
                    events.put(r.integer("id"), new ArrayList<>());
                }
                continue;
            }
            double t = line.has("t") ? fields.number("t") : endS;
            endS = Math.max(endS, t);
            switch (ev) {
                case "pos" -> robotEvents(events, fields).add(new Trace.Position(t,
                        new ItemPosition(fields.number("x"), fields.number("y"), fields.number("z"))));
                case "reachavoid" -> robotEvents(events, fields).add(new Trace.Call(t, fields.point("target"),
                        obstacles(file, number, fields.array("unsafe"))));
                case "flags" -> robotEvents(events, fields).add(new Trace.Flags(t, fields.bool("active"),
                        fields.bool("done"), fields.bool("failed")));
                default -> {
                    // Other events (blocks, shared values, logs, plans, faults) do not bear on D1–A1.
                }
            }
        }
        if (scenario == null) {
            throw new TraceFormatException(file, 0, "empty trace: no header line");
        }
        List<Trace.RobotTrace> robots = new ArrayList<>();
        for (Map.Entry<Integer, Header> entry : headers.entrySet()) {
            Header h = entry.getValue();
            robots.add(new Trace.RobotTrace(entry.getKey(), h.platform, h.qdMm, h.dtS, h.radiusMm, h.dims,
                    events.get(entry.getKey())));
        }
        return new Trace(scenario, robots, endS);
    }

    private record Header(String platform, double qdMm, double dtS, double radiusMm, int dims) {
    }

    private static List<Trace.Event> robotEvents(Map<Integer, List<Trace.Event>> events, Fields fields)
            throws TraceFormatException {
        int robot = fields.integer("robot");
        List<Trace.Event> list = events.get(robot);
        if (list == null) {
            throw fields.error("robot " + robot + " is not in the header");
        }
        return list;
    }

    private static Obstacles obstacles(String file, long number, List<JsonNode> items) throws TraceFormatException {
        List<Obstacle> obstacles = new ArrayList<>();
        for (JsonNode item : items) {
            Fields o = new Fields(file, number, item);
            String type = o.text("type");
            try {
                switch (type) {
                    case "box" -> obstacles.add(new BoxObstacle(o.triple("min"), o.triple("max")));
                    case "polygon" -> {
                        List<PlanarPoint> corners = new ArrayList<>();
                        for (JsonNode point : o.array("points")) {
                            if (!point.isArray() || point.size() != 2 || !point.get(0).isNumber()
                                    || !point.get(1).isNumber()) {
                                throw o.error("a polygon point is [x, y]");
                            }
                            corners.add(new PlanarPoint(point.get(0).asDouble(), point.get(1).asDouble()));
                        }
                        // An unbounded prism's zmin and zmax are written as null.
                        obstacles.add(new PrismObstacle(corners, o.bound("zmin", Double.NEGATIVE_INFINITY),
                                o.bound("zmax", Double.POSITIVE_INFINITY)));
                    }
                    case "ball", "column" -> obstacles.add(new RoundObstacle(o.triple("center"), o.number("radiusMm"),
                            type.equals("column")));
                    default -> throw o.error("unknown obstacle type '" + type + "'");
                }
            } catch (IllegalArgumentException e) {
                throw o.error("a malformed " + type + ": " + e.getMessage());
            }
        }
        return new Obstacles(obstacles);
    }

    /** Typed access to one object's fields, with errors that name the line. */
    private record Fields(String file, long number, JsonNode node) {
        TraceFormatException error(String message) {
            return new TraceFormatException(file, number, message);
        }

        private JsonNode field(String key) throws TraceFormatException {
            JsonNode value = node.get(key);
            if (value == null || value.isNull()) {
                throw error("missing field '" + key + "'");
            }
            return value;
        }

        String text(String key) throws TraceFormatException {
            JsonNode value = field(key);
            if (!value.isTextual()) {
                throw error("'" + key + "' must be a string");
            }
            return value.asText();
        }

        double number(String key) throws TraceFormatException {
            JsonNode value = field(key);
            if (!value.isNumber()) {
                throw error("'" + key + "' must be a number");
            }
            return value.asDouble();
        }

        /** A number, or {@code unbounded} where the field is null (how the writer spells an infinite bound). */
        double bound(String key, double unbounded) throws TraceFormatException {
            JsonNode value = node.get(key);
            if (value == null) {
                throw error("missing field '" + key + "'");
            }
            return value.isNull() ? unbounded : number(key);
        }

        int integer(String key) throws TraceFormatException {
            JsonNode value = field(key);
            if (!value.isIntegralNumber()) {
                throw error("'" + key + "' must be an integer");
            }
            return value.asInt();
        }

        boolean bool(String key) throws TraceFormatException {
            JsonNode value = field(key);
            if (!value.isBoolean()) {
                throw error("'" + key + "' must be true or false");
            }
            return value.asBoolean();
        }

        List<JsonNode> array(String key) throws TraceFormatException {
            JsonNode value = field(key);
            if (!value.isArray()) {
                throw error("'" + key + "' must be an array");
            }
            List<JsonNode> items = new ArrayList<>();
            value.forEach(items::add);
            return items;
        }

        ItemPosition point(String key) throws TraceFormatException {
            Fields p = new Fields(file, number, field(key));
            return new ItemPosition(p.number("x"), p.number("y"), p.number("z"));
        }

        ItemPosition triple(String key) throws TraceFormatException {
            List<JsonNode> xyz = array(key);
            if (xyz.size() != 3 || !xyz.get(0).isNumber() || !xyz.get(1).isNumber() || !xyz.get(2).isNumber()) {
                throw error("'" + key + "' must be [x, y, z]");
            }
            return new ItemPosition(xyz.get(0).asDouble(), xyz.get(1).asDouble(), xyz.get(2).asDouble());
        }
    }
}
