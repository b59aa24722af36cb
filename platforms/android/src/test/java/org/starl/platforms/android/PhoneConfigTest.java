package org.starl.platforms.android;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.starl.runtime.geom.BoxObstacle;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.PlanarPoint;
import org.starl.runtime.geom.PrismObstacle;
import org.starl.runtime.geom.RoundObstacle;

class PhoneConfigTest {
    static final Path NAME = Paths.get("config");
    static final String GOOD = """
            {"id": 1,
             "participants": ["127.0.0.1:7001", "127.0.0.1:7002"],
             "groupKey": {"passphrase": "lab key"},
             "bluetooth": "00:06:66:4A:1B:2C",
             "positions": {"port": 9002, "name": "create1"},
             "world": {"min": [0, 0, 0], "max": [4000, 3000, 0],
                       "obstacles": [{"type": "box", "min": [2800, 0, 0], "max": [3000, 800, 3000]}]},
             "inputs": {"waypoints": [[1000, 1000], [2000, 1500]]},
             "program": "org.starl.apps.WaypointRace"}
            """;

    @TempDir
    Path dir;

    private PhoneConfig parse(String text) throws PhoneConfigException {
        return PhoneConfig.parse(NAME, text, dir, null);
    }

    @Test
    void readsEveryKey() throws PhoneConfigException {
        PhoneConfig config = parse(GOOD);
        assertThat(config.id()).isEqualTo(1);
        assertThat(config.peers()).hasSize(2);
        assertThat(config.port()).isEqualTo(7002);
        assertThat(config.groupId()).isEqualTo(1);
        assertThat(config.feedPort()).isEqualTo(9002);
        assertThat(config.feedName()).isEqualTo("create1");
        assertThat(config.staleMicros()).isEqualTo(500_000);
        assertThat(config.worldMax()).isEqualTo(new ItemPosition(4000, 3000, 0));
        assertThat(config.inputs()).containsExactly(ItemPosition.of(1000, 1000), ItemPosition.of(2000, 1500));
        assertThat(config.obstacles().items()).hasSize(1);
        assertThat(config.bluetooth()).isEqualTo("00:06:66:4A:1B:2C");
        assertThat(config.program()).isEqualTo("org.starl.apps.WaypointRace");
    }

    @Test
    void namesTheBadKey() {
        assertThatThrownBy(() -> parse(GOOD.replace("\"id\": 1,", "\"id\": 1, \"colour\": \"red\",")))
                .hasMessageContaining("unknown key 'colour'");
        assertThatThrownBy(() -> parse(GOOD.replace(" \"bluetooth\": \"00:06:66:4A:1B:2C\",\n", "")))
                .hasMessage("config:1:1: bluetooth: missing");
        assertThatThrownBy(() -> parse(GOOD.replace("\"port\": 9002", "\"port\": \"x\"")))
                .hasMessage("config:5:24: positions.port: expected an integer, found \"x\"");
        assertThatThrownBy(() -> parse(GOOD.replace("[[1000, 1000], ", "[[1000], ")))
                .hasMessageContaining("inputs.waypoints[0]: expected [x, y] or [x, y, z] in millimetres");
    }

    @Test
    void aBadConfigIsRefusedAtItsLineColumnAndKeyPath() {
        // Invalid JSON: where the reader stopped, in the project's words.
        assertThatThrownBy(() -> parse(GOOD.replace("\"id\": 1,", "\"id\": 1")))
                .hasMessage("config:2:2: invalid JSON: expected ',' or the closing bracket, found '\"'");
        // The old properties format is not JSON.
        assertThatThrownBy(() -> parse("id=0\nbluetooth=00:06:66:4A:1B:2C\n"))
                .hasMessage("config:1:1: invalid JSON: unexpected word 'id' (text in JSON is in double quotes)");
        // A key given twice would be read as one of its values, silently.
        assertThatThrownBy(() -> parse(GOOD.replace("\"id\": 1,", "\"id\": 1, \"id\": 0,")))
                .hasMessageStartingWith("config:1:15: invalid JSON: the key 'id' is given twice");
        // A value checked after parsing still stands at its line and column.
        assertThatThrownBy(() -> parse(GOOD.replace("\"max\": [3000, 800, 3000]", "\"max\": [3000, 800, 2e9]")))
                .hasMessage("config:7:82: world.obstacles[0].max[2]: a coordinate must be a number of millimetres "
                        + "from -1,000,000,000 to 1,000,000,000, not 2.0E9");
        assertThatThrownBy(() -> parse(GOOD.replace("\"127.0.0.1:7002\"", "\"nowhere\"")))
                .hasMessage("config:2:37: participants[1]: expected HOST:PORT, found nowhere");
        assertThatThrownBy(() -> parse(GOOD.replace("\"id\": 1", "\"id\": 2")))
                .hasMessage("config:1:8: id: 2 has no address in participants (2 given, ids 0..1)");
        assertThatThrownBy(() -> parse("[1, 2]")).hasMessage("config:1:1: a phone config is a JSON object, not an array");
        assertThatThrownBy(() -> parse("  ")).hasMessage("config:1:1: the file is empty; a phone config is a JSON object");
    }

    @Test
    void takesEveryObstacleOfAScenario() throws PhoneConfigException {
        PhoneConfig config = parse(GOOD.replace("[{\"type\": \"box\", \"min\": [2800, 0, 0], \"max\": [3000, 800, 3000]}]",
                """
                [{"type": "box", "min": [2800, 1000, 0], "max": [3200, 3000, 3000]},
                 {"type": "polygon", "points": [[0, 0], [500, 0], [0, 500]], "zmax": 800},
                 {"type": "ball", "center": [1000, 1500, 1000], "radiusMm": 600},
                 {"type": "column", "center": [4000, 2500, 0], "radiusMm": 350}]"""));
        assertThat(config.obstacles()).isEqualTo(new Obstacles(List.of(
                new BoxObstacle(new ItemPosition(2800, 1000, 0), new ItemPosition(3200, 3000, 3000)),
                new PrismObstacle(List.of(new PlanarPoint(0, 0), new PlanarPoint(500, 0), new PlanarPoint(0, 500)),
                        Double.NEGATIVE_INFINITY, 800),
                RoundObstacle.ball(new ItemPosition(1000, 1500, 1000), 600),
                RoundObstacle.column(new ItemPosition(4000, 2500, 0), 350))));
    }

    @Test
    void aConfigFileFindsItsKeyFileBesideIt() throws Exception {
        Files.write(dir.resolve("lab.key"), new byte[32]);
        Path file = Files.writeString(dir.resolve("robot1.json"),
                GOOD.replace("{\"passphrase\": \"lab key\"}", "{\"file\": \"lab.key\"}"));
        assertThat(PhoneConfig.load(file).key()).isNotNull();
        Path missing = dir.resolve("none.json");
        assertThatThrownBy(() -> PhoneConfig.load(missing)).hasMessage(missing + ": no such file");
    }

    @Test
    void theAppsProgramMayBeLeftOutButNotContradicted() throws PhoneConfigException {
        String without = GOOD.replace(",\n \"program\": \"org.starl.apps.WaypointRace\"", "");
        assertThat(PhoneConfig.parse(NAME, without, dir, "org.starl.apps.Patrol").program())
                .isEqualTo("org.starl.apps.Patrol");
        assertThatThrownBy(() -> parse(without)).hasMessage("config:1:1: program: missing");
        assertThatThrownBy(() -> PhoneConfig.parse(NAME, GOOD, dir, "org.starl.apps.Patrol"))
                .hasMessage("config:9:13: program: this app runs org.starl.apps.Patrol, the config names "
                        + "org.starl.apps.WaypointRace");
    }
}
