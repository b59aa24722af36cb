package org.starl.sim.check;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.BufferedWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.starl.runtime.control.ControllerFactory;
import org.starl.runtime.trace.TraceWriter;
import org.starl.runtime.vars.ControlFlags;
import org.starl.sim.apps.AppLoader;
import org.starl.sim.apps.StarlSources;
import org.starl.sim.engine.Simulation;
import org.starl.sim.scenario.Scenario;
import org.starl.sim.scenario.ScenarioLoader;

/**
 * On real runs of the tour program (10 s round the wall, 2 mm of position noise, several seeds),
 * with the runtime's controller and with controllers that cheat, each of D1 to A1 is negative
 * exactly when the checker reports that property.
 */
class RobustnessOnRunsTest {
    private static final List<String> PROPERTIES = List.of("D1", "D2", "F1", "F2", "A1");

    @TempDir
    Path dir;

    /** How a run's controller behaves. */
    enum Kind {
        /** The runtime's controller: nothing fails. */
        FAITHFUL(null, "[1000, 500]", null),
        /** Says done one control period after each call, wherever the robot is: D1 fails. */
        EAGER_DONE(ControlFlags.DONE, "[1000, 500]", "D1"),
        /** Says failed one control period after each call, far from the wall: F1 fails. */
        EAGER_FAILED(ControlFlags.FAILED, "[1000, 500]", "F1"),
        /** Never sets a flag, though the robot starts on its first way-point: D2 fails. */
        NEVER_DONE(ControlFlags.STARTED, "[1000, 1000]", "D2");

        final ControlFlags flags;
        final String start;
        final String fails;

        Kind(ControlFlags flags, String start, String fails) {
            this.flags = flags;
            this.start = start;
            this.fails = fails;
        }
    }

    static Stream<Arguments> runs() {
        List<Arguments> runs = new ArrayList<>();
        for (Kind kind : Kind.values()) {
            for (long seed = 1; seed <= 3; seed++) {
                runs.add(Arguments.of(kind, seed));
            }
        }
        return runs.stream();
    }

    @ParameterizedTest(name = "{0} seed {1}")
    @MethodSource("runs")
    void eachPropertysValueIsNegativeExactlyWhenTheCheckerReportsIt(Kind kind, long seed) throws Exception {
        Path trace = run(kind, seed);
        List<Violation> violations = new SemanticsChecker().check(Trace.read(trace));
        RobustnessReport report = Robustness.measure(trace, RobustnessGoal.NONE, SemanticsChecker.DEFAULT_SLACK_S);
        for (String property : PROPERTIES) {
            boolean reported = violations.stream().anyMatch(v -> v.property().equals(property));
            assertThat(report.value(property) < 0).as(kind + " seed " + seed + ": " + property + " = "
                    + report.find(property).orElseThrow() + ", violations " + violations).isEqualTo(reported);
        }
        if (kind.fails == null) {
            assertThat(violations).isEmpty();
            // The robot reached its first way-point: D1 was measured, not vacuous.
            assertThat(report.value("D1")).isPositive().isLessThan(100);
            assertThat(report.value("unsafeClearance")).isPositive().isFinite();
        } else {
            assertThat(report.value(kind.fails)).as(report.toString()).isNegative();
        }
    }

    private Path run(Kind kind, long seed) throws Exception {
        Path file = dir.resolve("tour.json");
        Files.writeString(file, "{\"name\": \"tour\", \"app\": \""
                + Path.of("..", "apps", "reach-avoid-tour", "tour.starl").toAbsolutePath().normalize()
                + "\", \"until\": 10,"
                + " \"world\": {\"min\": [0, 0, 0], \"max\": [5000, 3000, 3000],"
                + "   \"obstacles\": [{\"type\": \"box\", \"min\": [2300, 0, 0], \"max\": [2700, 2000, 3000]}]},"
                + " \"inputs\": {\"waypoints\": [[1000, 1000], [4000, 1000]]},"
                + " \"environment\": {\"positionNoiseMm\": 2.0},"
                + " \"robots\": [{\"platform\": \"irobot-create\", \"start\": " + kind.start + "}]}");
        Scenario scenario = new ScenarioLoader().load(file);
        AppLoader apps = new AppLoader(new StarlSources());
        apps.load(scenario.robots().get(0).app());
        Path trace = dir.resolve(kind + "-" + seed + ".jsonl");
        ControllerFactory controllers = kind.flags == null ? ControllerFactory.REACH_AVOID
                : FlagsAfterEachCall.setting(kind.flags);
        try (BufferedWriter out = Files.newBufferedWriter(trace, StandardCharsets.UTF_8);
             TraceWriter writer = new TraceWriter(out)) {
            new Simulation(scenario, apps.loaded(), seed, 10, writer, null, controllers).run();
        }
        return trace;
    }
}
