package org.starl.sim.apps;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import java.util.stream.LongStream;
import java.util.stream.Stream;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.starl.sim.engine.Simulation;
import org.starl.sim.scenario.ScenarioLoader;

/**
 * Robots that meet: antipodal swaps, the bundled way-point race with contact on, and a head-on
 * pair in a corridor one robot wide. Every run must end by {@code allDone} with every robot
 * where its program sent it, no two bodies overlapping by more than 1 mm at any physics step
 * (the simulator's own measure of true positions), and D1–A1 holding on the trace.
 */
class SharedSpaceTest {
    private static final Path APPS = Path.of("..", "apps").toAbsolutePath().normalize();
    private static final Path EXAMPLES = Path.of("..", "examples").toAbsolutePath().normalize();
    private static final String CREATE = "irobot-create";
    private static final String DRONE = "ardrone2";
    private static final double DRONE_RADIUS_MM = 340;
    private static final double LARGEST_OVERLAP_MM = 1;
    private static final String WIND = "\"windMps\": 0.5, \"gustMps\": 0.2, \"windDirectionDeg\": 90, ";
    private static final ObjectMapper JSON = new ObjectMapper();

    @TempDir
    Path dir;

    /** What a run did: how it ended, its trace, and the deepest overlap between two bodies seen. */
    private record Run(Simulation.Result result, Path trace, List<String> lines, double deepestOverlapMm) {
    }

    static Stream<Arguments> swaps() {
        List<Arguments> swaps = new ArrayList<>();
        for (int n : new int[] {2, 8, 16}) {
            for (String team : new String[] {"creates", "drones", "mixed"}) {
                LongStream.rangeClosed(1, 10).forEach(seed -> swaps.add(Arguments.of(team, n, seed)));
            }
        }
        return swaps.stream();
    }

    /**
     * Robots on a circle each go to the point opposite: Creates; drones in wind; a team of
     * both round a post at the centre that every straight leg would cross.
     */
    @ParameterizedTest(name = "swap of {1} {0}, seed {2}")
    @MethodSource("swaps")
    void everyRobotOfAnAntipodalSwapArrives(String team, int n, long seed) throws Exception {
        // Drones need the widest circle: their bodies are the largest.
        double circleMm = Math.max(2000, Math.ceil((2 * DRONE_RADIUS_MM + 300) / (2 * Math.sin(Math.PI / n)) / 100) * 100);
        double side = 2 * (circleMm + 1500);
        double centre = side / 2;
        List<String> robots = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            String platform = team.equals("creates") ? CREATE : team.equals("drones") ? DRONE : i % 2 == 0 ? CREATE : DRONE;
            double angle = 2 * Math.PI * i / n;
            robots.add(String.format(Locale.ROOT, "{\"platform\": \"%s\", \"start\": [%.1f, %.1f, 0], \"heading\": %.4f}",
                    platform, centre + circleMm * Math.cos(angle), centre + circleMm * Math.sin(angle), angle + Math.PI));
        }
        String post = team.equals("mixed") ? String.format(Locale.ROOT,
                ", \"obstacles\": [{\"type\": \"box\", \"min\": [%s, %s, 0], \"max\": [%s, %s, 3000]}]",
                centre - 200, centre - 200, centre + 200, centre + 200) : "";
        String json = String.format(Locale.ROOT, """
                {"name": "swap", "app": "%s", "seed": %d, "until": 150,
                 "world": {"min": [0, 0, 0], "max": [%s, %s, 3000]%s},
                 "inputs": {"waypoints": [[%s, %s, 1000]]},
                 "robots": [%s],
                 "network": {"delayMs": 15, "jitterMs": 5, "loss": 0.1},
                 "environment": {%s"positionNoiseMm": 2},
                 "stopWhen": "allDone"}""", APPS.resolve("antipodal-swap/swap.starl"), seed, side, side, post,
                centre, centre, String.join(", ", robots), team.equals("creates") ? "" : WIND);
        Run run = run("swap-" + team + "-" + n, seed, json);
        assertThat(run.result().reason()).isEqualTo(Simulation.EndReason.ALL_DONE);
        for (int i = 0; i < n; i++) {
            String robot = "\"robot\":" + i + ",";
            assertThat(run.lines()).as("robot %d arrived", i)
                    .anyMatch(line -> line.contains(robot) && line.contains("\"text\":\"arrived at"));
        }
        assertThat(run.deepestOverlapMm()).isLessThanOrEqualTo(LARGEST_OVERLAP_MM);
    }

    static Stream<Arguments> races() {
        return Stream.of(Arguments.of(List.of(CREATE, CREATE, CREATE)), Arguments.of(List.of(DRONE, DRONE, DRONE)),
                Arguments.of(List.of(CREATE, DRONE, CREATE)), Arguments.of(List.of(DRONE, CREATE, DRONE)));
    }

    /** The bundled race, with robot contact on as it ships, on every team: every robot learns all six are covered. */
    @ParameterizedTest(name = "the bundled race on {0}")
    @MethodSource("races")
    void theBundledRaceEndsWithEveryWaypointCoveredAtEveryRobot(List<String> team) throws Exception {
        ObjectNode scenario = (ObjectNode) JSON.readTree(EXAMPLES.resolve("waypoint-race.json").toFile());
        scenario.put("app", APPS.resolve("waypoint-race/waypoint-race.starl").toString());
        ArrayNode robots = (ArrayNode) scenario.get("robots");
        for (int i = 0; i < robots.size(); i++) {
            ((ObjectNode) robots.get(i)).put("platform", team.get(i));
        }
        Run run = run("race", scenario.get("seed").asLong(), JSON.writeValueAsString(scenario));
        assertThat(run.result().reason()).isEqualTo(Simulation.EndReason.ALL_DONE);
        int waypoints = scenario.get("inputs").get("waypoints").size();
        Map<Integer, Integer> lastIndex = new TreeMap<>();
        for (String line : run.lines()) {
            if (line.contains("\"name\":\"sharedIndex\"")) {
                JsonNode event = JSON.readTree(line);
                lastIndex.put(event.get("robot").asInt(), event.get("value").asInt());
            }
        }
        assertThat(lastIndex).hasSize(team.size()).allSatisfy((robot, index) -> assertThat(index).isEqualTo(waypoints));
        assertThat(run.deepestOverlapMm()).isLessThanOrEqualTo(LARGEST_OVERLAP_MM);
    }

    static Stream<Long> seeds() {
        return LongStream.rangeClosed(1, 5).boxed();
    }

    /**
     * Two Creates head-on in a corridor 500 mm wide (a Create is 330 mm across, so they cannot
     * pass in it): the one with the higher id backs out and lets the other through; both arrive.
     */
    @ParameterizedTest(name = "corridor, seed {0}")
    @MethodSource("seeds")
    void aHeadOnPairInACorridorOneWideYieldsAndBothArrive(long seed) throws Exception {
        String json = String.format(Locale.ROOT, """
                {"name": "corridor", "app": "%s", "seed": %d, "until": 120,
                 "world": {"min": [0, 0, 0], "max": [6000, 2000, 3000],
                   "obstacles": [{"type": "box", "min": [2000, 0, 0], "max": [4000, 750, 3000]},
                                 {"type": "box", "min": [2000, 1250, 0], "max": [4000, 2000, 3000]}]},
                 "inputs": {"waypoints": [[3000, 1000, 0]]},
                 "robots": [{"platform": "irobot-create", "start": [800, 1000], "heading": 0},
                            {"platform": "irobot-create", "start": [5200, 1000], "heading": 3.14159}],
                 "network": {"delayMs": 15, "jitterMs": 5, "loss": 0.1},
                 "environment": {"positionNoiseMm": 2},
                 "stopWhen": "allDone"}""", APPS.resolve("antipodal-swap/swap.starl"), seed);
        Run run = run("corridor", seed, json);
        assertThat(run.result().reason()).isEqualTo(Simulation.EndReason.ALL_DONE);
        double[] arrivedS = new double[2];
        for (String line : run.lines()) {
            if (line.contains("\"text\":\"arrived at")) {
                JsonNode event = JSON.readTree(line);
                arrivedS[event.get("robot").asInt()] = event.get("t").asDouble();
            }
        }
        assertThat(arrivedS[0]).as("robot 0 arrives").isPositive();
        assertThat(arrivedS[1]).as("robot 1 arrives").isPositive();
        assertThat(arrivedS[0]).as("robot 0 goes first").isLessThan(arrivedS[1]);
        assertThat(run.deepestOverlapMm()).isLessThanOrEqualTo(LARGEST_OVERLAP_MM);
    }

    private Run run(String name, long seed, String json) throws Exception {
        Path file = dir.resolve(name + "-" + seed + ".json");
        Files.writeString(file, json);
        ScenarioRun.Outcome run = ScenarioRun.run(file, seed, new ScenarioLoader().load(file).untilS(), null);
        return new Run(run.result(), run.trace(), run.lines(), run.result().largestOverlapMm());
    }
}
