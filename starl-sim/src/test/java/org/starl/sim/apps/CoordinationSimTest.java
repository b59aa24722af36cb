package org.starl.sim.apps;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.BufferedWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.starl.sim.check.TraceAssertions;
import org.starl.sim.engine.Simulation;
import org.starl.sim.scenario.Scenario;
import org.starl.sim.scenario.ScenarioLoader;
import org.starl.runtime.trace.TraceWriter;

/** Atomic blocks in the simulator, compiled by the real compiler, over a lossy, duplicating network. */
class CoordinationSimTest {
    private static final Path COUNTER = Path.of("src", "test", "resources", "coord", "atomic-counter.starl")
            .toAbsolutePath();

    private static final Path ELECT = Path.of("src", "test", "resources", "coord", "elect-meet-agree.starl")
            .toAbsolutePath();

    @TempDir
    Path dir;

    private List<String> run(Path app, int robots, long seed, double loss, double duplicate) throws Exception {
        List<String> specs = new ArrayList<>();
        for (int id = 0; id < robots; id++) {
            specs.add(String.format(Locale.ROOT, "{\"platform\": \"%s\", \"start\": [%d, %d, 0]}",
                    id % 2 == 0 ? "irobot-create" : "ardrone2", 700 + 1100 * (id % 5), 700 + 1500 * (id / 5)));
        }
        String json = String.format(Locale.ROOT, """
                {"name": "coordination", "app": "%s", "seed": %d, "until": 30, "stopWhen": "allDone",
                 "world": {"max": [6000, 3000, 3000]}, "robots": [%s],
                 "network": {"delayMs": 15, "jitterMs": 5, "loss": %s, "duplicate": %s}}""",
                app.toString().replace("\\", "\\\\"), seed, String.join(", ", specs), loss, duplicate);
        Path file = dir.resolve("scenario-" + seed + ".json");
        Files.writeString(file, json);
        // Waiting for leader(), a barrier or a decision enables no block, yet "all done" waits for them.
        ScenarioRun.Outcome run = ScenarioRun.run(file, seed, 30, null);
        assertThat(run.result().reason()).isEqualTo(Simulation.EndReason.ALL_DONE);
        return run.lines();
    }

    @ParameterizedTest(name = "{0} robots, seed {1}")
    @CsvSource({"3, 1", "5, 2", "6, 3"})
    void everyRobotLearnsTheSameLeaderPassesTheBarrierAndDecidesTheSameValue(int robots, long seed)
            throws Exception {
        List<String> decisions = run(ELECT, robots, seed, 0.3, 0.1).stream()
                .filter(line -> line.contains("\"text\":\"leader ")).toList();
        assertThat(decisions).hasSize(robots);
        String text = decisions.get(0).replaceAll(".*\"text\":\"", "");
        assertThat(text).matches("leader 0 decision [0-9]*5\"}");
        assertThat(decisions).allMatch(line -> line.endsWith(text));
    }

    @ParameterizedTest(name = "{0} robots, seed {1}")
    @CsvSource({"3, 1", "3, 2", "5, 3", "5, 4", "8, 5"})
    void everyIncrementInsideAnAtomicBlockCountsAtEveryRobot(int robots, long seed) throws Exception {
        List<String> specs = new ArrayList<>();
        for (int id = 0; id < robots; id++) {
            specs.add(String.format(Locale.ROOT, "{\"platform\": \"%s\", \"start\": [%d, %d, 0]}",
                    id % 2 == 0 ? "irobot-create" : "ardrone2", 700 + 1100 * (id % 5), 700 + 1500 * (id / 5)));
        }
        String json = String.format(Locale.ROOT, """
                {"name": "atomic-counter", "app": "%s", "seed": %d, "until": 120, "stopWhen": "allDone", "world": {"max": [6000, 3000, 3000]},
                 "robots": [%s], "network": {"delayMs": 15, "jitterMs": 5, "loss": 0.3, "duplicate": 0.1}}""",
                COUNTER.toString().replace("\\", "\\\\"), seed, String.join(", ", specs));
        Path file = dir.resolve("counter.json");
        Files.writeString(file, json);
        Scenario scenario = new ScenarioLoader().load(file);
        AppLoader apps = new AppLoader(new StarlSources());
        apps.load(scenario.robots().get(0).app());
        Path trace = dir.resolve("counter.jsonl");
        Simulation.Result result;
        try (BufferedWriter out = Files.newBufferedWriter(trace, StandardCharsets.UTF_8);
             TraceWriter writer = new TraceWriter(out)) {
            result = new Simulation(scenario, apps.loaded(), seed, 120, writer, null).run();
        }
        TraceAssertions.assertSemantics(trace);
        List<String> lines = Files.readAllLines(trace);
        // All done means every replica equal at the end; each robot saw exactly 5 * n, none more.
        assertThat(result.reason()).isEqualTo(Simulation.EndReason.ALL_DONE);
        assertThat(lines.stream().filter(line -> line.contains("counter at " + 5 * robots)).count())
                .isEqualTo(robots);
        assertThat(lines).noneMatch(line -> line.contains("counter over"));
    }
}
