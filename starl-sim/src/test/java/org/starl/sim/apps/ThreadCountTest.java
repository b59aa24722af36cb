package org.starl.sim.apps;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Consumer;
import java.util.stream.Stream;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.junit.jupiter.params.provider.ValueSource;
import org.starl.runtime.trace.TraceWriter;
import org.starl.sim.engine.Simulation;
import org.starl.sim.scenario.Scenario;
import org.starl.sim.scenario.ScenarioLoader;

/**
 * A run's trace is the same, byte for byte, whatever the number of threads the robots run on:
 * every example, and crowded variants with a crash, a partition, a radio range, message
 * duplication and a radio without delay, on 1, 2, 3 and 8 threads, and on 1 or 2 as the run chooses.
 */
class ThreadCountTest {
    private static final Path EXAMPLES = Path.of("..", "examples").toAbsolutePath().normalize();
    private static final int[] THREADS = {1, 2, 3, 8};
    /** Long enough for robots to meet, plan around each other and exchange thousands of datagrams. */
    private static final double UNTIL_S = 30;

    @TempDir
    Path dir;

    static Stream<Path> examples() throws IOException {
        try (Stream<Path> files = Files.list(EXAMPLES)) {
            return files.filter(f -> f.toString().endsWith(".json")).sorted().toList().stream();
        }
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("examples")
    void everyExampleGivesTheSameTraceOnAnyNumberOfThreads(Path example) throws Exception {
        assertSameTraceOnEveryThreadCount(new ScenarioLoader().load(example));
    }

    /** The way-point race of 16 Creates all after the same way-point, with the network's every fault. */
    @ParameterizedTest(name = "{0}")
    @ValueSource(strings = {
            "{\"delayMs\": 15, \"jitterMs\": 5, \"loss\": 0.1, \"duplicate\": 0.05}",
            "{\"delayMs\": 15, \"jitterMs\": 5, \"loss\": 0.05, \"rangeMm\": 2500}",
            "{\"delayMs\": 0, \"jitterMs\": 0}",
            "{\"delayMs\": 3, \"jitterMs\": 3, \"loss\": 0.2}"})
    void aCrowdedRaceWithFaultsGivesTheSameTraceOnAnyNumberOfThreads(String network) throws Exception {
        assertSameTraceOnEveryThreadCount(scene("waypoint-race", """
                {"name": "crowded-race", "app": "%1$s", "seed": 11, "until": 20,
                 "world": {"min": [0, 0, 0], "max": [6000, 4000, 3000],
                   "obstacles": [{"type": "box", "min": [2800, 1000, 0], "max": [3200, 3000, 3000]}]},
                 "inputs": {"waypoints": [[3000, 500, 0], [3000, 3500, 0], [1000, 2000, 0], [5000, 2000, 0]]},
                 "robots": [{"platform": "irobot-create", "count": 16, "layout": "random"}],
                 "network": %2$s,
                 "environment": {"positionNoiseMm": 2.0},
                 "faults": [{"at": 6, "kind": "crash", "robot": 3},
                            {"at": 8, "until": 14, "kind": "partition", "groups": [[0, 1, 2, 4, 5, 6, 7, 8, 9, 10], [11, 12, 13, 14, 15]]}]}""",
                network));
    }

    /**
     * The formation program on 64 Creates: every robot writes its position in every iteration, so
     * windows hold thousands of deliveries, whose queueing on the robots' clocks runs side by side.
     */
    @org.junit.jupiter.api.Test
    void aTeamWhoseWindowsHoldThousandsOfDeliveriesGivesTheSameTraceOnAnyNumberOfThreads() throws Exception {
        assertSameTraceOnEveryThreadCount(scene("formation", """
                {"name": "formation-64", "app": "%1$s", "seed": 7, "until": 4,
                 "world": {"min": [0, 0, 0], "max": [20000, 20000, 3000]},
                 "robots": [{"platform": "irobot-create", "count": 64, "layout": "random"}],
                 "network": {"delayMs": 15, "jitterMs": 5, "loss": 0.05, "duplicate": 0.02}}"""));
    }

    /**
     * 512 Creates, enough that the world's step shares their plants out among the threads, all
     * after the same way-points round an obstacle: they jam, push and slide along each other;
     * one crashes among them.
     */
    @org.junit.jupiter.api.Test
    void aJamOfATeamLargeEnoughToShareTheWorldsStepGivesTheSameTraceOnAnyNumberOfThreads() throws Exception {
        Scenario scenario = scene("waypoint-race", """
                {"name": "jam-512", "app": "%1$s", "seed": 5, "until": 20,
                 "world": {"min": [0, 0, 0], "max": [15000, 15000, 3000],
                   "obstacles": [{"type": "box", "min": [7300, 7300, 0], "max": [7700, 7700, 3000]}]},
                 "inputs": {"waypoints": [[7500, 6800, 0], [7500, 8200, 0], [6800, 7500, 0], [8200, 7500, 0]]},
                 "robots": [{"platform": "irobot-create", "count": 512, "layout": "random"}],
                 "network": {"delayMs": 15, "jitterMs": 5, "loss": 0.05},
                 "faults": [{"at": 3, "kind": "crash", "robot": 7}]}""");
        // The world's step shares plants out from 512 robots on (World.PLANTS_WORTH_SHARING).
        assertThat(scenario.robots()).hasSizeGreaterThanOrEqualTo(512);
        String trace = assertSameTraceOnEveryThreadCount(scenario);
        assertThat(trace).as("robots meet robots").contains("\"with\":\"robot ");
        // Found in each plant's own step, on the step's threads, and acted on after, in id order.
        assertThat(trace).as("robots run into the obstacle and the world's side")
                .contains("\"with\":\"obstacle\"").contains("\"with\":\"wall\"");
    }

    /**
     * The scenario {@code json} for the program of {@code apps/APP}, whose path takes the place of
     * {@code %1$s}; {@code more} fill {@code %2$s} and after.
     */
    private Scenario scene(String app, String json, Object... more) throws Exception {
        Path source = EXAMPLES.resolveSibling("apps").resolve(app).resolve(app + ".starl");
        Object[] values = new Object[more.length + 1];
        values[0] = source.toString().replace("\\", "\\\\");
        System.arraycopy(more, 0, values, 1, more.length);
        Path file = dir.resolve(app + ".json");
        Files.writeString(file, json.formatted(values));
        return new ScenarioLoader().load(file);
    }

    private static String assertSameTraceOnEveryThreadCount(Scenario scenario) throws Exception {
        AppLoader apps = new AppLoader(new StarlSources());
        for (Scenario.RobotSpec robot : scenario.robots()) {
            apps.load(robot.app());
        }
        List<String> traces = new ArrayList<>();
        for (int threads : THREADS) {
            traces.add(trace(scenario, apps, simulation -> simulation.useThreads(threads)));
        }
        assertThat(traces.get(0).lines().count()).as("the trace has the run in it").isGreaterThan(100);
        for (int i = 1; i < THREADS.length; i++) {
            assertThat(traces.get(i)).as("the trace on %d threads against 1", THREADS[i]).isEqualTo(traces.get(0));
        }
        // Chosen as the run goes: its trials alone switch the way dozens of times in a run this long.
        assertThat(trace(scenario, apps, simulation -> simulation.useThreadsAsFast(2)))
                .as("the trace on 1 or 2 threads, chosen, against 1").isEqualTo(traces.get(0));
        return traces.get(0);
    }

    private static String trace(Scenario scenario, AppLoader apps, Consumer<Simulation> threads) throws Exception {
        StringWriter out = new StringWriter();
        try (TraceWriter writer = new TraceWriter(out)) {
            Simulation simulation = new Simulation(scenario, apps.loaded(), scenario.seed(),
                    Math.min(UNTIL_S, scenario.untilS()), writer, null);
            threads.accept(simulation);
            simulation.run();
        }
        return out.toString();
    }
}
