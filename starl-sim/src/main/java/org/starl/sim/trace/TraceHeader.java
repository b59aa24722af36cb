package org.starl.sim.trace;

import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonToken;
import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import org.starl.json.JsonKeyPath;
import org.starl.sim.scenario.ScenarioLimits;

/**
 * The header of a trace, its first line ({@code {"ev": "meta", ...}}): the scenario, the seed and
 * each robot's parameters, what the checker judges by and the plots and replay draw. Every field
 * is checked against its range, and the robots are counted before the line is parsed: the one
 * check of the header that every reader of traces makes.
 *
 * @param scenario the scenario's name
 * @param seed the run's seed
 * @param robots the robots, in the header's order
 */
public record TraceHeader(String scenario, long seed, List<Robot> robots) {
    /** The most robots of a trace: as many as a scenario may have. */
    public static final int MAX_ROBOTS = ScenarioLimits.MAX_ROBOTS;

    /**
     * One robot of the header.
     *
     * @param id its id, unique in the header
     * @param platform its platform's name
     * @param qdMm how close to a target counts as reached, mm; positive
     * @param dtS the dwell time, s; positive
     * @param radiusMm its body's radius, mm; positive
     * @param dims 2 for a ground robot, 3 for an aircraft
     */
    public record Robot(int id, String platform, double qdMm, double dtS, double radiusMm, int dims) {
    }

    /**
     * Refuses a header that lists more than {@link #MAX_ROBOTS} robots, at the first one too many,
     * reading {@code text} as a stream: nothing is built for the robots. A line that is not JSON is
     * left for the parser to report.
     */
    static void countRobots(TraceLines lines, long number, String text) throws TraceFormatException {
        try (JsonParser parser = TraceLines.factory().createParser(text)) {
            JsonKeyPath path = new JsonKeyPath();
            JsonToken token;
            while ((token = parser.nextToken()) != null) {
                if (path.advance(token, parser) && path.depth() == 2 && path.index() >= MAX_ROBOTS
                        && path.enclosingPattern().equals("robots")) {
                    throw lines.error(number, parser.currentTokenLocation(), "robots", String.format(Locale.ROOT,
                            "more than %,d robots; a trace has at most %<,d", MAX_ROBOTS));
                }
            }
        } catch (IOException e) {
            // Not JSON, or beyond the reader's limits: parsing the line says where.
        }
    }

    /** The header in {@code line}, checked. */
    static TraceHeader of(TraceLines lines, TraceLines.Line line) throws TraceFormatException {
        JsonNode node = line.node();
        if (!node.path("ev").asText("").equals("meta")) {
            throw new TraceFormatException(lines.file(), line.number(),
                    "the first line must be the header {\"ev\": \"meta\", ...}");
        }
        Fields header = new Fields(lines, line, node, "");
        String scenario = header.text("scenario");
        long seed = header.integer("seed", Long.MIN_VALUE, Long.MAX_VALUE);
        JsonNode list = header.field("robots");
        if (!list.isArray()) {
            throw lines.error(line, "robots", "must be an array of the robots");
        }
        List<Robot> robots = new ArrayList<>();
        Set<Integer> ids = new HashSet<>();
        for (int i = 0; i < list.size(); i++) {
            String at = "robots[" + i + "]";
            if (!list.get(i).isObject()) {
                throw lines.error(line, at, "a robot is an object {\"id\", \"platform\", \"qdMm\", \"dtS\", \"radiusMm\", "
                        + "\"dims\"}");
            }
            Fields r = new Fields(lines, line, list.get(i), at);
            int id = (int) r.integer("id", 0, Integer.MAX_VALUE);
            if (!ids.add(id)) {
                throw lines.error(line, at + ".id", "robot " + id + " is listed twice");
            }
            String platform = r.text("platform");
            double qdMm = r.positive("qdMm", ScenarioLimits.MAX_COORDINATE_MM, "millimetres");
            double dtS = r.positive("dtS", ScenarioLimits.MAX_TIME_S, "seconds");
            double radiusMm = r.positive("radiusMm", ScenarioLimits.MAX_COORDINATE_MM, "millimetres");
            int dims = (int) r.integer("dims", Integer.MIN_VALUE, Integer.MAX_VALUE);
            if (dims != 2 && dims != 3) {
                throw lines.error(line, at + ".dims", "must be 2 (a ground robot) or 3 (an aircraft), not " + dims);
            }
            robots.add(new Robot(id, platform, qdMm, dtS, radiusMm, dims));
        }
        return new TraceHeader(scenario, seed, List.copyOf(robots));
    }

    /** Typed access to the fields of one object of the header, with errors at the field. */
    private record Fields(TraceLines lines, TraceLines.Line line, JsonNode node, String path) {
        private String at(String key) {
            return path.isEmpty() ? key : path + "." + key;
        }

        JsonNode field(String key) throws TraceFormatException {
            JsonNode value = node.get(key);
            if (value == null || value.isNull()) {
                throw lines.error(line, path, "missing field '" + key + "'");
            }
            return value;
        }

        String text(String key) throws TraceFormatException {
            JsonNode value = field(key);
            if (!value.isTextual()) {
                throw lines.error(line, at(key), "must be a string");
            }
            return value.asText();
        }

        long integer(String key, long min, long max) throws TraceFormatException {
            JsonNode value = field(key);
            if (!value.isIntegralNumber() || !value.canConvertToLong() || value.asLong() < min || value.asLong() > max) {
                throw lines.error(line, at(key), "must be an integer" + (min == 0 ? " from 0 to " + max : "")
                        + ", not " + value);
            }
            return value.asLong();
        }

        double positive(String key, double max, String unit) throws TraceFormatException {
            JsonNode value = field(key);
            if (!value.isNumber() || !(value.asDouble() > 0 && value.asDouble() <= max)) {
                throw lines.error(line, at(key), String.format(Locale.ROOT,
                        "must be a positive number of %s, at most %,.0f, not %s", unit, max, value));
            }
            return value.asDouble();
        }
    }
}
