package org.starl.sim.apps;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.BufferedWriter;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.starl.sim.check.TraceAssertions;
import org.starl.sim.engine.Simulation;
import org.starl.sim.scenario.Scenario;
import org.starl.sim.scenario.ScenarioLoader;
import org.starl.runtime.trace.TraceWriter;

/**
 * Every scenario in {@code examples/} loads, compiles its app from source and runs, and its
 * trace meets D1–A1: among them the paper's two programs (formation, way-point race) on
 * iRobot Creates.
 */
class ExamplesTest {
    private static final Path EXAMPLES = Path.of("..", "examples").toAbsolutePath().normalize();

    @TempDir
    Path dir;

    static Stream<Path> examples() throws IOException {
        try (Stream<Path> files = Files.list(EXAMPLES)) {
            return files.filter(f -> f.toString().endsWith(".json")).sorted().toList().stream();
        }
    }

    static Stream<Path> apps() throws IOException {
        try (Stream<Path> files = Files.walk(EXAMPLES.resolveSibling("apps"))) {
            return files.filter(f -> f.toString().endsWith(".starl")).sorted().toList().stream();
        }
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("apps")
    void everyAppCompilesToAProgram(Path app) throws Exception {
        assertThat(new StarlSources().compile(app)).isNotNull();
        assertThat(app.resolveSibling("README.md")).as("the app's README").exists();
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("examples")
    void runsAndMeetsTheSemantics(Path example) throws Exception {
        Scenario scenario = new ScenarioLoader().load(example);
        AppLoader apps = new AppLoader(new StarlSources());
        for (Scenario.RobotSpec robot : scenario.robots()) {
            apps.load(robot.app());
        }
        Path trace = dir.resolve(scenario.name() + ".jsonl");
        Simulation.Result result;
        try (BufferedWriter out = Files.newBufferedWriter(trace, StandardCharsets.UTF_8);
             TraceWriter writer = new TraceWriter(out)) {
            result = new Simulation(scenario, apps.loaded(), scenario.seed(), Math.min(60, scenario.untilS()), writer, null)
                    .run();
        }
        TraceAssertions.assertSemantics(trace);
        assertThat(result.robots()).allSatisfy(robot -> {
            assertThat(robot.calls()).as("robot %d called doReachAvoid", robot.id()).isPositive();
            assertThat(robot.stopReason()).as("robot %d's program ran without a run-time error", robot.id()).isNull();
        });
    }
}
