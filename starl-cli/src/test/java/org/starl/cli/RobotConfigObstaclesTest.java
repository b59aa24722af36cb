package org.starl.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.starl.runtime.geom.BoxObstacle;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.PlanarPoint;
import org.starl.runtime.geom.PrismObstacle;
import org.starl.runtime.geom.RoundObstacle;

/** A robot config's world takes every obstacle a scenario takes, checked as a scenario's are, refused at its line and column. */
class RobotConfigObstaclesTest {
    @TempDir
    Path dir;
    private Path device;

    @BeforeEach
    void setUp() throws IOException {
        // A regular file stands in for the device: the checks only need it to exist and be openable.
        device = Files.writeString(dir.resolve("fake-tty"), "");
    }

    private Path config(String obstacles) throws IOException {
        return Files.writeString(dir.resolve("robot.json"), """
                {"id": 0, "participants": ["127.0.0.1:17001", "127.0.0.1:17002"],
                 "groupKey": {"passphrase": "secret"},
                 "platform": {"name": "irobot-create", "device": "%s"},
                 "positions": {"port": 19001, "name": "create0"},
                 "world": {"min": [0, 0, 0], "max": [6000, 4000, 3000], "obstacles": %s}}
                """.formatted(device, obstacles));
    }

    @Test
    void everyObstacleTypeOfAScenarioIsTaken() throws Exception {
        RobotConfig robot = new RobotConfigLoader().load(config("""
                [{"type": "box", "min": [2800, 1000, 0], "max": [3200, 3000, 3000]},
                 {"type": "polygon", "points": [[0, 0], [500, 0], [0, 500]], "zmax": 800},
                 {"type": "ball", "center": [1000, 1500, 1000], "radiusMm": 600},
                 {"type": "column", "center": [4000, 2500, 0], "radiusMm": 350}]"""));
        assertThat(robot.obstacles()).isEqualTo(new Obstacles(List.of(
                new BoxObstacle(new ItemPosition(2800, 1000, 0), new ItemPosition(3200, 3000, 3000)),
                new PrismObstacle(List.of(new PlanarPoint(0, 0), new PlanarPoint(500, 0), new PlanarPoint(0, 500)),
                        Double.NEGATIVE_INFINITY, 800),
                RoundObstacle.ball(new ItemPosition(1000, 1500, 1000), 600),
                RoundObstacle.column(new ItemPosition(4000, 2500, 0), 350))));
    }

    @Test
    void aBadObstacleIsRefusedAtItsFieldInAScenariosWords() throws Exception {
        Path file = config("[{\"type\": \"box\", \"min\": [0, 0, 0], \"max\": [1, 1, 1]},"
                + " {\"type\": \"ball\", \"center\": [0, 0, 0]}]");
        assertThatThrownBy(() -> new RobotConfigLoader().load(file)).isInstanceOf(RobotConfigException.class)
                .hasMessage(file + ":5:124: world.obstacles[1]: a ball needs 'center' and 'radiusMm'");
        Path cylinder = config("[{\"type\": \"cylinder\", \"center\": [0, 0, 0], \"radiusMm\": 5}]");
        assertThatThrownBy(() -> new RobotConfigLoader().load(cylinder)).hasMessage(cylinder
                + ":5:80: world.obstacles[0].type: unknown obstacle type 'cylinder'; known types: box, polygon, ball, column");
        Path far = config("[{\"type\": \"box\", \"min\": [0, 0, 0], \"max\": [1, 1, 2e9]}]");
        assertThatThrownBy(() -> new RobotConfigLoader().load(far)).hasMessage(far + ":5:119: world.obstacles[0].max[2]: "
                + "a coordinate must be a number of millimetres from -1,000,000,000 to 1,000,000,000, not 2.0E9");
    }
}
