package org.starl.bench;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.starl.sim.scenario.Scenario;
import org.starl.sim.scenario.ScenarioLoader;

class RaceBenchmarkTest {
    @TempDir
    Path dir;

    @Test
    void theLargestRaceFitsItsArenaAndTheWayPointsScaleWithIt() throws Exception {
        Files.writeString(dir.resolve("waypoint-race.starl"), "stands for the app");
        Path file = dir.resolve("race-256.json");
        Files.writeString(file, RaceBenchmark.scenario(256, RaceBenchmark.VIRTUAL_S));
        Scenario race = new ScenarioLoader().load(file);
        assertThat(race.robots()).hasSize(256);
        assertThat(race.world().max().x()).isEqualTo(48_000);
        assertThat(race.waypoints()).hasSize(24);
        assertThat(race.waypoints().get(1).x()).isEqualTo(40_000);
    }

    @Test
    void aSmallRaceRunsTheSameOnOneAndTwoThreadsAndReachesWayPoints() {
        Path folder = TimedScenario.folderWith("waypoint-race.starl", "starl-race-test");
        TimedScenario.Outcome one = TimedScenario.run(folder.resolve("one.json"), RaceBenchmark.scenario(4, 20), 20,
                TimedScenario.Threads.fixed(1));
        TimedScenario.Outcome two = TimedScenario.run(folder.resolve("two.json"), RaceBenchmark.scenario(4, 20), 20,
                TimedScenario.Threads.fixed(2));
        TimedScenario.Outcome chosen = TimedScenario.run(folder.resolve("chosen.json"), RaceBenchmark.scenario(4, 20),
                20, TimedScenario.Threads.chosen(2));
        assertThat(one.callsDone()).isPositive().isEqualTo(two.callsDone()).isEqualTo(chosen.callsDone());
        assertThat(two.result().messagesSent()).isEqualTo(one.result().messagesSent());
        assertThat(chosen.result().messagesSent()).isEqualTo(one.result().messagesSent());
        assertThat(one.speed()).isPositive();
        assertThat(TimedScenario.Threads.chosen(2).label("4 robots")).isEqualTo("4 robots, 1 or 2 threads, chosen");
        assertThat(TimedScenario.Threads.fixed(1).label("4 robots")).isEqualTo("4 robots, 1 thread");
    }
}
