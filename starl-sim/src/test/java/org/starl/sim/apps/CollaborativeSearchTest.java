package org.starl.sim.apps;

import static org.assertj.core.api.Assertions.assertThat;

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
import org.starl.sim.check.TraceAssertions;
import org.starl.sim.engine.Simulation;
import org.starl.sim.scenario.Scenario;
import org.starl.sim.scenario.ScenarioLoader;
import org.starl.runtime.trace.TraceWriter;

/**
 * The collaborative search (paper §4.2) covers every room on Creates, on drones and on a mixed
 * team, also when a robot or the leader crashes mid-search; D1–A1 hold on every trace.
 */
class CollaborativeSearchTest {
    private static final Path APP = Path.of("..", "apps", "collaborative-search", "search.starl").toAbsolutePath()
            .normalize();
    private static final String CREATE = "irobot-create";
    private static final String DRONE = "ardrone2";
    // The first rooms (near row) are off the straight line between a robot and its second room,
    // so that a robot crashing on its way (it stays where it stops) blocks no entrance.
    private static final String ROOMS = "[[500, 1800, 1000], [2500, 1800, 1000], [4500, 1800, 1000],"
            + " [1500, 3200, 1000], [3500, 3200, 1000], [5500, 3200, 1000]]";
    private static final int ROOM_COUNT = 6;
    private static final int[] START_X = {1000, 3000, 5000};

    @TempDir
    Path dir;

    static Stream<Arguments> teams() {
        return Stream.of(
                Arguments.of(List.of(CREATE, CREATE, CREATE), -1, 1L),
                Arguments.of(List.of(DRONE, DRONE, DRONE), -1, 2L),
                Arguments.of(List.of(CREATE, DRONE, CREATE), -1, 3L),
                Arguments.of(List.of(CREATE, CREATE, CREATE), 2, 4L),
                Arguments.of(List.of(DRONE, CREATE, DRONE), 1, 5L),
                Arguments.of(List.of(CREATE, CREATE, CREATE), 0, 6L),
                Arguments.of(List.of(DRONE, DRONE, CREATE), 0, 7L));
    }

    @ParameterizedTest(name = "{0}, crash of robot {1} (-1: none), seed {2}")
    @MethodSource("teams")
    void everyRoomIsSearched(List<String> platforms, int crash, long seed) throws Exception {
        List<String> robots = new ArrayList<>();
        for (int id = 0; id < platforms.size(); id++) {
            robots.add(String.format(Locale.ROOT, "{\"platform\": \"%s\", \"start\": [%d, 600, 0]}", platforms.get(id),
                    START_X[id]));
        }
        // Robot 0 is the leader; at 3 s every robot is half way to its first room.
        String faults = crash < 0 ? "" : "{\"at\": 3.0, \"kind\": \"crash\", \"robot\": " + crash + "}";
        String json = String.format(Locale.ROOT, """
                {"name": "collaborative-search", "app": "%s", "seed": %d, "until": 150,
                 "world": {"max": [6000, 4000, 3000]}, "inputs": {"waypoints": %s}, "robots": [%s],
                 "network": {"delayMs": 15, "jitterMs": 5, "loss": 0.1}, "faults": [%s],
                 "environment": {"positionNoiseMm": 3}}""",
                APP.toString().replace("\\", "\\\\"), seed, ROOMS, String.join(", ", robots), faults);
        Path file = dir.resolve("search.json");
        Files.writeString(file, json);
        Scenario scenario = new ScenarioLoader().load(file);
        AppLoader apps = new AppLoader(new StarlSources());
        apps.load(scenario.robots().get(0).app());
        Path trace = dir.resolve("search.jsonl");
        try (BufferedWriter out = Files.newBufferedWriter(trace, StandardCharsets.UTF_8);
             TraceWriter writer = new TraceWriter(out)) {
            new Simulation(scenario, apps.loaded(), seed, 150, writer, null).run();
        }
        TraceAssertions.assertSemantics(trace);
        List<String> lines = Files.readAllLines(trace);
        for (int room = 0; room < ROOM_COUNT; room++) {
            String searched = "\"text\":\"searched room " + room + "\"";
            assertThat(lines).as("room %d", room).anyMatch(line -> line.contains(searched));
        }
        for (int id = 0; id < platforms.size(); id++) {
            String finished = "\"robot\":" + id + ",\"text\":\"all rooms searched\"";
            if (id != crash) {
                assertThat(lines).as("robot %d", id).anyMatch(line -> line.contains(finished));
            }
        }
        if (crash == 0) {
            // The leader crashed: robot 1 took over and assigned the leader's rooms again.
            assertThat(lines).anyMatch(line -> line.contains("\"text\":\"leader 1 assigns"));
        }
    }
}
