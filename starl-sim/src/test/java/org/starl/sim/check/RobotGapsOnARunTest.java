package org.starl.sim.check;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.BufferedWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.starl.runtime.trace.TraceWriter;
import org.starl.sim.CrowdedRace;
import org.starl.sim.apps.AppLoader;
import org.starl.sim.apps.StarlSources;
import org.starl.sim.engine.Simulation;
import org.starl.sim.scenario.Scenario;
import org.starl.sim.scenario.ScenarioLoader;

/**
 * The gap report of a real run: the paper's way-point race (three Creates chasing the same
 * points, 2 mm of sensor noise) for 20 s, against brute force over the same trace.
 */
class RobotGapsOnARunTest {

    @TempDir
    Path dir;

    @Test
    void theRaceSmallestGapAndOverlapsAreWhatBruteForceFinds() throws Exception {
        Scenario scenario = new ScenarioLoader().load(CrowdedRace.write(dir));
        AppLoader apps = new AppLoader(new StarlSources());
        for (Scenario.RobotSpec robot : scenario.robots()) {
            apps.load(robot.app());
        }
        Path file = dir.resolve("race.jsonl");
        try (BufferedWriter out = Files.newBufferedWriter(file, StandardCharsets.UTF_8);
             TraceWriter writer = new TraceWriter(out)) {
            new Simulation(scenario, apps.loaded(), scenario.seed(), 20, writer, null).run();
        }
        Trace trace = Trace.read(file);
        GapReport report = RobotGaps.measure(trace);
        GapReport bruteForce = BruteForceGaps.measure(trace);

        assertThat(report.closest()).isNotNull().isEqualTo(bruteForce.closest());
        assertThat(report.overlaps()).isEqualTo(bruteForce.overlaps());
        // The racers crowd the way-points: they come within a few centimetres of each other.
        assertThat(report.closest().gapMm()).isLessThan(50);
        // The simulator never lets two bodies overlap, so what the fixes show is the sensor noise:
        // 2 mm per axis per robot is about 3 mm on a distance, and 15 mm would be five of those.
        TraceAssertions.assertNoOverlapOver(file, 15);
    }
}
