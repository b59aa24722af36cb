package org.starl.bench;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.platform.Platform;
import org.starl.runtime.platform.Platforms;
import org.starl.sim.scenario.Scenario;
import org.starl.sim.scenario.ScenarioLoader;

class WallTourBenchmarkTest {
    @TempDir
    Path dir;

    @Test
    void everyPlatformGetsALoadableTourAtItsHeightAndAircraftGetTheWind() throws Exception {
        Files.writeString(dir.resolve("tour.starl"), "");
        List<Platform> platforms = Platforms.all();
        assertThat(platforms).isNotEmpty();
        for (Platform platform : platforms) {
            Path file = dir.resolve(platform.name() + ".json");
            Files.writeString(file, WallTourScenario.json(platform, "tour.starl"));

            Scenario scenario = new ScenarioLoader().load(file);

            boolean aircraft = platform.defaults().dims() == 3;
            assertThat(scenario.waypoints()).as(platform.name()).hasSize(4)
                    .allSatisfy(p -> assertThat(p.z()).isEqualTo(aircraft ? 1000 : 0));
            assertThat(scenario.environment().windMps()).as(platform.name()).isEqualTo(aircraft ? 0.5 : 0);
            assertThat(scenario.environment().positionNoiseMm()).isEqualTo(2);
            assertThat(scenario.robots()).singleElement()
                    .satisfies(robot -> assertThat(robot.start().position()).isEqualTo(new ItemPosition(600, 600, 0)));
        }
    }

    @Test
    void aGroundRobotFinishesTheTourInTheSimulator() {
        Platform ground = Platforms.all().stream().filter(p -> p.defaults().dims() == 2).findFirst().orElseThrow();

        List<Benchmark.Figure> figures = new WallTourBenchmark(List.of(ground), 2).run();

        assertThat(figures).contains(new Benchmark.Figure(ground.name() + ": tours finished", 2, "of 2"));
        assertThat(figures).filteredOn(f -> f.name().endsWith(": min"))
                .hasSize(4)
                .allSatisfy(f -> assertThat(f.value()).as(f.name())
                        .isGreaterThanOrEqualTo(ground.defaults().dtS()).isLessThan(WallTourScenario.UNTIL_S));
    }
}
