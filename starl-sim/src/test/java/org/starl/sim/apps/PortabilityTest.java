package org.starl.sim.apps;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.BufferedWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.stream.Stream;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.trace.TraceWriter;
import org.starl.sim.check.Trace;
import org.starl.sim.check.TraceAssertions;
import org.starl.sim.engine.RobotSummary;
import org.starl.sim.engine.Simulation;
import org.starl.sim.scenario.Scenario;
import org.starl.sim.scenario.ScenarioLoader;

/**
 * The paper's claim on our own system: the same compiled programs, on iRobot Creates, on
 * AR.Drones and on mixed teams, with sensor noise, message loss and (for drones) wind, meet
 * D1–A1 on every trace and do their jobs.
 */
class PortabilityTest {
    private static final Path APPS = Path.of("..", "apps").toAbsolutePath().normalize();
    private static final String WALL = "{\"type\": \"box\", \"min\": [2300, 0, 0], \"max\": [2700, 2000, 3000]}";
    private static final String CREATE = "irobot-create";
    private static final String DRONE = "ardrone2";
    /** Creates within the circle formation's tolerance: every slot within 150 mm of even spacing. */
    private static final double CIRCLE_TOLERANCE_MM = 150;
    /** The formation started at equilibrium keeps its shape and place within this. */
    private static final double FORMATION_TOLERANCE_MM = 100;
    /** Drones are up and hovering by then (take-off takes about 4 s, more in wind). */
    private static final double TAKE_OFF_S = 10;
    /** How far a formation may drift as a whole: its place is a neutral mode of the heuristic. */
    private static final double FORMATION_DRIFT_MM = 1000;
    /** The triangle's robots start on this circle, off the equilibrium's 1000 mm. */
    private static final double TRIANGLE_START_RADIUS_MM = 700;

    @TempDir
    Path dir;

    private record Run(Simulation.Result result, Path trace, List<String> lines) {
    }

    private Run run(String name, String app, long seed, double until, String world, String inputs, String robots,
                    String environment) throws Exception {
        String json = String.format(Locale.ROOT, """
                {"name": "%s", "app": "%s", "seed": %d, "until": %s, "world": %s, "inputs": {"waypoints": %s},
                 "robots": [%s], "network": {"delayMs": 15, "jitterMs": 5, "loss": 0.1},
                 "environment": %s}""", name, APPS.resolve(app), seed, until, world, inputs, robots, environment);
        Path file = dir.resolve(name + "-" + seed + ".json");
        Files.writeString(file, json);
        ScenarioRun.Outcome run = ScenarioRun.run(file, seed, until, null);
        return new Run(run.result(), run.trace(), run.lines());
    }

    private static String noise(boolean wind) {
        return wind ? "{\"positionNoiseMm\": 3, \"windMps\": 0.5, \"gustMps\": 0.2, \"windDirectionDeg\": 90}"
                : "{\"positionNoiseMm\": 3}";
    }

    static Stream<Arguments> tours() {
        return Stream.of(Arguments.of(CREATE, 1L), Arguments.of(CREATE, 2L), Arguments.of(DRONE, 1L),
                Arguments.of(DRONE, 2L));
    }

    @ParameterizedTest(name = "tour on {0}, seed {1}")
    @MethodSource("tours")
    void theTourVisitsItsFourPointsInOrder(String platform, long seed) throws Exception {
        String[] points = {"[1000, 1000, 1000]", "[4000, 1000, 1000]", "[4000, 2500, 1000]", "[1000, 2500, 1000]"};
        Run run = run("tour", "reach-avoid-tour/tour.starl", seed, 90,
                "{\"max\": [5000, 3000, 3000], \"obstacles\": [" + WALL + "]}", "[" + String.join(", ", points) + "]",
                "{\"platform\": \"" + platform + "\", \"start\": [600, 600, 0]}", noise(platform.equals(DRONE)));
        RobotSummary robot = run.result().robots().get(0);
        assertThat(robot.done()).isEqualTo(4);
        List<Trace.Call> calls = new ArrayList<>();
        for (Trace.Event event : Trace.read(run.trace()).robots().get(0).events()) {
            if (event instanceof Trace.Call call) {
                calls.add(call);
            }
        }
        assertThat(calls).extracting(call -> call.target().x(), call -> call.target().y())
                .startsWith(org.assertj.core.groups.Tuple.tuple(1000.0, 1000.0))
                .containsSubsequence(org.assertj.core.groups.Tuple.tuple(1000.0, 1000.0),
                        org.assertj.core.groups.Tuple.tuple(4000.0, 1000.0),
                        org.assertj.core.groups.Tuple.tuple(4000.0, 2500.0),
                        org.assertj.core.groups.Tuple.tuple(1000.0, 2500.0));
        for (int leg = 0; leg < 4; leg++) {
            String reached = "reached way-point " + leg + " at";
            assertThat(run.lines()).anyMatch(line -> line.contains(reached));
        }
    }

    static Stream<Arguments> races() {
        return Stream.of(
                Arguments.of(List.of(CREATE, CREATE, CREATE), 1L), Arguments.of(List.of(CREATE, CREATE, CREATE), 2L),
                Arguments.of(List.of(DRONE, DRONE, DRONE), 1L),
                Arguments.of(List.of(CREATE, DRONE, CREATE), 1L), Arguments.of(List.of(DRONE, CREATE, DRONE), 2L));
    }

    private static final String RACE_POINTS = "[[1000, 1000, 1000], [5000, 1000, 1000], [5000, 3000, 1000],"
            + " [1000, 3000, 1000], [3000, 500, 1000], [3000, 3500, 1000]]";

    private static String raceWorld(boolean robotContact) {
        return "{\"max\": [6000, 4000, 3000], \"robotContact\": " + robotContact + ", \"obstacles\": [{\"type\": \"box\","
                + " \"min\": [2800, 1500, 0], \"max\": [3200, 2500, 3000]}]}";
    }

    private static String raceTeam(List<String> team) {
        String[] starts = {"[500, 500, 0]", "[5500, 3500, 0]", "[500, 3500, 0]"};
        List<String> robots = new ArrayList<>();
        for (int i = 0; i < team.size(); i++) {
            robots.add("{\"platform\": \"" + team.get(i) + "\", \"start\": " + starts[i] + "}");
        }
        return String.join(", ", robots);
    }

    /**
     * The robots all chase the same way-point and nothing in the program keeps them apart, so
     * the race is judged with robots passing through each other (obstacles still count).
     */
    @ParameterizedTest(name = "race on {0}, seed {1}")
    @MethodSource("races")
    void theRaceCoversEveryWaypoint(List<String> team, long seed) throws Exception {
        Run run = run("race", "waypoint-race/waypoint-race.starl", seed, 150, raceWorld(false), RACE_POINTS,
                raceTeam(team), noise(team.contains(DRONE)));
        assertThat(run.lines()).as("some robot learned that all six way-points are covered")
                .anyMatch(line -> line.contains("\"name\":\"sharedIndex\"") && line.endsWith("\"value\":6}"));
    }

    @ParameterizedTest(name = "formation at equilibrium, seed {0}")
    @MethodSource("seeds")
    void theFormationStartedOnARegularPolygonStaysOne(long seed) throws Exception {
        // Five robots on a regular pentagon whose vertex-to-opposite-edge height is len = 1500 mm.
        double circumradius = 1500 / (1 + Math.cos(Math.PI / 5));
        Run run = run("formation", "formation/formation.starl", seed, 40, "{\"max\": [6000, 6000, 3000]}", "[]",
                String.format(Locale.ROOT, "{\"platform\": \"%s\", \"count\": 5, \"layout\": \"circle\", \"radiusMm\": %s}",
                        CREATE, circumradius), noise(false));
        assertEvenlySpacedOnACircle(lastPositions(run), circumradius, FORMATION_TOLERANCE_MM);
        for (RobotSummary robot : run.result().robots()) {
            assertThat(robot.travelledMm()).as("robot %d moved off its vertex", robot.id()).isLessThan(FORMATION_TOLERANCE_MM);
        }
    }

    static Stream<Arguments> triangles() {
        return Stream.of(Arguments.of(List.of(CREATE, CREATE, CREATE), 1L),
                Arguments.of(List.of(DRONE, DRONE, DRONE), 1L), Arguments.of(List.of(DRONE, DRONE, DRONE), 2L),
                Arguments.of(List.of(CREATE, DRONE, CREATE), 1L), Arguments.of(List.of(DRONE, CREATE, DRONE), 2L));
    }

    /**
     * Three robots (n = 3: the odd size whose regular polygon is a stable equilibrium of the
     * heuristic; for five and more it is unstable, see apps/formation/README.md) start on the
     * ground on a circle smaller than the triangle of height len. From 10 s on (drones take off
     * and drift meanwhile), every second, they are a regular triangle of height len to within
     * the loosest q_d of the team. The triangle as a whole may drift, since the program has no
     * notion of place, but not far.
     */
    @ParameterizedTest(name = "formation of {0}, seed {1}")
    @MethodSource("triangles")
    void theTriangleFormsAndHoldsOnEveryTeam(List<String> team, long seed) throws Exception {
        double circumradius = 1500 / (1 + Math.cos(Math.PI / 3));
        List<String> robots = new ArrayList<>();
        for (int i = 0; i < team.size(); i++) {
            double angle = 2 * Math.PI * i / team.size();
            robots.add(String.format(Locale.ROOT, "{\"platform\": \"%s\", \"start\": [%s, %s, 0]}", team.get(i),
                    3000 + TRIANGLE_START_RADIUS_MM * Math.cos(angle), 3000 + TRIANGLE_START_RADIUS_MM * Math.sin(angle)));
        }
        double untilS = 60;
        Run run = run("triangle", "formation/formation.starl", seed, untilS, "{\"max\": [6000, 6000, 3000]}", "[]",
                String.join(", ", robots), noise(team.contains(DRONE)));
        Trace trace = Trace.read(run.trace());
        double toleranceMm = trace.robots().stream().mapToDouble(Trace.RobotTrace::qdMm).max().orElseThrow();
        for (double t = TAKE_OFF_S; t <= untilS; t += 1) {
            List<ItemPosition> points = positionsAt(trace, t);
            assertEvenlySpacedOnACircle(points, circumradius, toleranceMm);
            ItemPosition centroid = centroid(points);
            assertThat(Math.hypot(centroid.x() - 3000, centroid.y() - 3000)).as("the triangle's drift at %s s", t)
                    .isLessThan(FORMATION_DRIFT_MM);
        }
    }

    static Stream<Arguments> patrols() {
        return Stream.of(Arguments.of(List.of(CREATE, CREATE, CREATE), 1L), Arguments.of(List.of(DRONE, DRONE, DRONE), 1L),
                Arguments.of(List.of(CREATE, DRONE, CREATE), 2L));
    }

    /** Every robot goes round its square at least twice, and every robot hears of every lap count. */
    @ParameterizedTest(name = "patrol of {0}, seed {1}")
    @MethodSource("patrols")
    void everyPatrollerLapsAndEveryoneHearsOfIt(List<String> team, long seed) throws Exception {
        String[] starts = {"[1000, 1000, 0]", "[3500, 1000, 0]", "[1000, 3500, 0]"};
        List<String> robots = new ArrayList<>();
        for (int i = 0; i < team.size(); i++) {
            robots.add("{\"platform\": \"" + team.get(i) + "\", \"start\": " + starts[i] + "}");
        }
        Run run = run("patrol", "patrol/patrol.starl", seed, 60, "{\"max\": [6000, 6000, 3000]}", "[]",
                String.join(", ", robots), noise(team.contains(DRONE)));
        int[][] heard = new int[team.size()][team.size()];
        for (JsonNode event : events(run, "shared")) {
            if (event.get("name").asText().equals("lap")) {
                heard[event.get("robot").asInt()][event.get("owner").asInt()] = event.get("value").asInt();
            }
        }
        for (int listener = 0; listener < team.size(); listener++) {
            for (int owner = 0; owner < team.size(); owner++) {
                assertThat(heard[listener][owner]).as("laps of robot %d as robot %d last heard", owner, listener)
                        .isGreaterThanOrEqualTo(2);
            }
        }
        for (Trace.RobotTrace robot : Trace.read(run.trace()).robots()) {
            if (robot.dims() == 3) {
                assertThat(positionsAfter(robot, TAKE_OFF_S)).as("robot %d flies its square", robot.id())
                        .allMatch(p -> p.z() > 500);
            }
        }
    }

    private static List<JsonNode> events(Run run, String kind) throws Exception {
        ObjectMapper json = new ObjectMapper();
        List<JsonNode> events = new ArrayList<>();
        for (String line : run.lines()) {
            JsonNode event = json.readTree(line);
            if (event.get("ev").asText().equals(kind)) {
                events.add(event);
            }
        }
        return events;
    }

    private static List<ItemPosition> positionsAfter(Trace.RobotTrace robot, double tS) {
        List<ItemPosition> after = new ArrayList<>();
        for (Trace.Event event : robot.events()) {
            if (event instanceof Trace.Position position && position.t() >= tS) {
                after.add(position.position());
            }
        }
        return after;
    }

    static Stream<Long> seeds() {
        return Stream.of(1L, 2L);
    }

    static Stream<Arguments> circles() {
        return Stream.of(Arguments.of(List.of(CREATE, CREATE, CREATE, CREATE, CREATE, CREATE), 1L),
                Arguments.of(List.of(CREATE, CREATE, CREATE, CREATE, CREATE, CREATE, CREATE), 2L),
                Arguments.of(List.of(CREATE, DRONE, CREATE, DRONE, CREATE), 3L));
    }

    @ParameterizedTest(name = "circle formation of {0}, seed {1}")
    @MethodSource("circles")
    void theCircleFormationConvergesFromRandomStarts(List<String> team, long seed) throws Exception {
        List<String> robots = new ArrayList<>();
        for (String platform : team) {
            robots.add("{\"platform\": \"" + platform + "\", \"count\": 1, \"layout\": \"random\"}");
        }
        Run run = run("circle", "circle-formation/circle-formation.starl", seed, 100, "{\"max\": [6000, 6000, 3000]}",
                "[]", String.join(", ", robots), noise(team.contains(DRONE)));
        assertEvenlySpacedOnACircle(lastPositions(run), 1000, CIRCLE_TOLERANCE_MM);
    }

    /** Every robot's last recorded position at or before {@code tS}, in robot order. */
    private static List<ItemPosition> positionsAt(Trace trace, double tS) {
        List<ItemPosition> at = new ArrayList<>();
        for (Trace.RobotTrace robot : trace.robots()) {
            ItemPosition last = null;
            for (Trace.Event event : robot.events()) {
                if (event instanceof Trace.Position position && position.t() <= tS) {
                    last = position.position();
                }
            }
            at.add(last);
        }
        return at;
    }

    private static ItemPosition centroid(List<ItemPosition> points) {
        return new ItemPosition(points.stream().mapToDouble(ItemPosition::x).average().orElseThrow(),
                points.stream().mapToDouble(ItemPosition::y).average().orElseThrow(), 0);
    }

    private static List<ItemPosition> lastPositions(Run run) throws Exception {
        return positionsAt(Trace.read(run.trace()), Double.POSITIVE_INFINITY);
    }

    /** All points within {@code toleranceMm} of n evenly spaced slots on a circle around their centroid. */
    private static void assertEvenlySpacedOnACircle(List<ItemPosition> points, double radiusMm, double toleranceMm) {
        int n = points.size();
        ItemPosition centre = centroid(points);
        double cx = centre.x();
        double cy = centre.y();
        List<Double> angles = new ArrayList<>();
        for (ItemPosition p : points) {
            assertThat(Math.hypot(p.x() - cx, p.y() - cy)).as("distance from the centroid of " + p)
                    .isCloseTo(radiusMm, org.assertj.core.data.Offset.offset(toleranceMm));
            angles.add(Math.atan2(p.y() - cy, p.x() - cx));
        }
        angles.sort(Double::compare);
        double step = 2 * Math.PI / n;
        for (int i = 0; i < n; i++) {
            double gap = (i + 1 < n ? angles.get(i + 1) : angles.get(0) + 2 * Math.PI) - angles.get(i);
            // An angular error of toleranceMm at the circle's radius.
            assertThat(Math.abs(gap - step) * radiusMm).as("gap %d between neighbours", i)
                    .isLessThan(2 * toleranceMm);
        }
    }
}
