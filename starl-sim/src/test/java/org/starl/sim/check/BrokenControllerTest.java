package org.starl.sim.check;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.BufferedWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.starl.runtime.trace.TraceWriter;
import org.starl.runtime.vars.ControlFlags;
import org.starl.sim.apps.AppLoader;
import org.starl.sim.apps.StarlSources;
import org.starl.sim.engine.Simulation;
import org.starl.sim.scenario.Scenario;
import org.starl.sim.scenario.ScenarioLoader;

/** The checker catches a controller that cheats, on a real simulation of a real program. */
class BrokenControllerTest {
    @TempDir
    Path dir;

    @Test
    void aControllerThatSetsDoneEarlyIsCaughtAsD1() throws Exception {
        Path file = dir.resolve("tour.json");
        Files.writeString(file, "{\"name\": \"cheat\", \"app\": \""
                + Path.of("..", "apps", "reach-avoid-tour", "tour.starl").toAbsolutePath().normalize()
                + "\", \"until\": 10, \"inputs\": {\"waypoints\": [[1000, 1000], [4000, 1000]]},"
                + " \"robots\": [{\"platform\": \"irobot-create\", \"start\": [1000, 500]}]}");
        Scenario scenario = new ScenarioLoader().load(file);
        AppLoader apps = new AppLoader(new StarlSources());
        apps.load(scenario.robots().get(0).app());
        Path trace = dir.resolve("cheat.jsonl");
        try (BufferedWriter out = Files.newBufferedWriter(trace, StandardCharsets.UTF_8);
             TraceWriter writer = new TraceWriter(out)) {
            new Simulation(scenario, apps.loaded(), 1, 10, writer, null, FlagsAfterEachCall.setting(ControlFlags.DONE))
                    .run();
        }
        List<Violation> violations = new SemanticsChecker().check(Trace.read(trace));
        assertThat(violations).isNotEmpty().allMatch(v -> v.robot() == 0);
        assertThat(violations).extracting(Violation::property).contains("D1");
        assertThat(violations.get(0).why()).contains("done was set but the robot was never within q_d");
    }
}
