package org.starl.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.starl.platforms.android.PhoneConfig;
import org.starl.runtime.geom.BoxObstacle;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacle;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.PlanarPoint;
import org.starl.runtime.geom.PrismObstacle;
import org.starl.runtime.geom.RoundObstacle;
import org.starl.sim.scenario.ScenarioLoader;

/**
 * One obstacle syntax: the same JSON text in a scenario's world, in ROBOT.json's and in a phone's
 * config is read to the same runtime obstacle, and refused with the same key path and words.
 */
class OneObstacleSyntaxTest {
    @TempDir
    Path dir;
    private Path device;

    @BeforeEach
    void setUp() throws IOException {
        // A regular file stands in for the Create's device: the config's checks only need it to open.
        device = Files.writeString(dir.resolve("fake-tty"), "");
    }

    static Stream<Arguments> everyKind() {
        return Stream.of(
                Arguments.of("{\"type\": \"box\", \"min\": [2800, 1000, 0], \"max\": [3200, 3000, 3000]}",
                        new BoxObstacle(new ItemPosition(2800, 1000, 0), new ItemPosition(3200, 3000, 3000))),
                Arguments.of("{\"type\": \"polygon\", \"points\": [[0, 0], [500, 0], [0, 500]], \"zmin\": 100, "
                        + "\"zmax\": 800}", new PrismObstacle(List.of(new PlanarPoint(0, 0), new PlanarPoint(500, 0),
                        new PlanarPoint(0, 500)), 100, 800)),
                Arguments.of("{\"type\": \"polygon\", \"points\": [[1000, 0], [1500, 0], [1500, 400], [1000, 400]]}",
                        new PrismObstacle(List.of(new PlanarPoint(1000, 0), new PlanarPoint(1500, 0),
                                new PlanarPoint(1500, 400), new PlanarPoint(1000, 400)),
                                Double.NEGATIVE_INFINITY, Double.POSITIVE_INFINITY)),
                Arguments.of("{\"type\": \"ball\", \"center\": [1000.5, 1500, 1000], \"radiusMm\": 600}",
                        RoundObstacle.ball(new ItemPosition(1000.5, 1500, 1000), 600)),
                Arguments.of("{\"type\": \"column\", \"center\": [4000, 2500, 0], \"radiusMm\": 350.25}",
                        RoundObstacle.column(new ItemPosition(4000, 2500, 0), 350.25)));
    }

    @ParameterizedTest
    @MethodSource("everyKind")
    void theSameTextIsTheSameObstacleEverywhere(String obstacle, Obstacle expected) throws Exception {
        Obstacles one = new Obstacles(List.of(expected));
        assertThat(new ScenarioLoader().load(scenario(obstacle)).obstacles()).isEqualTo(one);
        assertThat(new RobotConfigLoader().load(robot(obstacle)).obstacles()).isEqualTo(one);
        assertThat(PhoneConfig.load(phone(obstacle)).obstacles()).isEqualTo(one);
    }

    static Stream<Arguments> refused() {
        return Stream.of(
                Arguments.of("{\"type\": \"ball\", \"center\": [0, 0, 0]}", "world.obstacles[0]: a ball needs 'center' "
                        + "and 'radiusMm'"),
                Arguments.of("{\"type\": \"polygon\", \"points\": [[0, 0], [1, 1]]}",
                        "world.obstacles[0].points: a polygon needs at least 3 points"),
                Arguments.of("{\"type\": \"box\", \"min\": [0, 0, 0], \"max\": [1, 1, 1], \"radiusMm\": 3}",
                        "world.obstacles[0].radiusMm: a box has 'min' and 'max' only; 'radiusMm' is for balls and "
                                + "columns"),
                Arguments.of("{\"type\": \"cylinder\", \"center\": [0, 0, 0], \"radiusMm\": 5}",
                        "world.obstacles[0].type: unknown obstacle type 'cylinder'; known types: box, polygon, ball, "
                                + "column"));
    }

    @ParameterizedTest
    @MethodSource("refused")
    void theSameTextIsRefusedInTheSameWordsEverywhere(String obstacle, String error) throws Exception {
        // Every file names the same key path with the same words, at the obstacle's line (6 in each).
        Path scenario = scenario(obstacle);
        assertThatThrownBy(() -> new ScenarioLoader().load(scenario)).hasMessageStartingWith(scenario + ":6:")
                .hasMessageEndingWith(": " + error);
        Path robot = robot(obstacle);
        assertThatThrownBy(() -> new RobotConfigLoader().load(robot)).hasMessageStartingWith(robot + ":6:")
                .hasMessageEndingWith(": " + error);
        Path phone = phone(obstacle);
        assertThatThrownBy(() -> PhoneConfig.load(phone)).hasMessageStartingWith(phone + ":6:")
                .hasMessageEndingWith(": " + error);
    }

    private Path scenario(String obstacle) throws IOException {
        return Files.writeString(dir.resolve("scenario.json"), """
                {"app": "%s",
                 "until": 10,
                 "robots": [{"platform": "irobot-create", "start": [5800, 3800]}],
                 "world": {"min": [0, 0, 0], "max": [6000, 4000, 3000],
                  "obstacles": [
                   %s]}}
                """.formatted(RunEndToEndTest.RACE, obstacle));
    }

    private Path robot(String obstacle) throws IOException {
        return Files.writeString(dir.resolve("robot.json"), """
                {"id": 0, "participants": ["127.0.0.1:17001"], "groupKey": {"passphrase": "secret"},
                 "platform": {"name": "irobot-create", "device": "%s"},
                 "positions": {"port": 19001, "name": "create0"},
                 "world": {"min": [0, 0, 0], "max": [6000, 4000, 3000],
                  "obstacles": [
                   %s]}}
                """.formatted(device, obstacle));
    }

    private Path phone(String obstacle) throws IOException {
        return Files.writeString(dir.resolve("phone.json"), """
                {"id": 0, "participants": ["127.0.0.1:17001"], "groupKey": {"passphrase": "secret"},
                 "bluetooth": "00:06:66:4A:1B:2C", "program": "org.starl.apps.WaypointRace",
                 "positions": {"port": 19001, "name": "create0"},
                 "world": {"min": [0, 0, 0], "max": [6000, 4000, 3000],
                  "obstacles": [
                   %s]}}
                """.formatted(obstacle));
    }
}
