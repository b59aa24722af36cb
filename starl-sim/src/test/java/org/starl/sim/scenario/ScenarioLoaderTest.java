package org.starl.sim.scenario;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.RoundObstacle;

class ScenarioLoaderTest {
    @TempDir
    Path dir;

    private Path write(String json) throws IOException {
        Files.writeString(dir.resolve("tour.jar"), "not really a jar; the loader only checks it exists");
        Path file = dir.resolve("s.json");
        Files.writeString(file, json);
        return file;
    }

    private static final String ROBOT = "{\"platform\": \"test-unicycle\", \"start\": [1000, 500]}";

    @Test
    void aMinimalScenarioGetsEveryDefault() throws Exception {
        Scenario scenario = new ScenarioLoader().load(write("{\"app\": \"tour.jar\", \"robots\": [" + ROBOT + "]}"));
        assertThat(scenario.name()).isEqualTo("s");
        assertThat(scenario.seed()).isZero();
        assertThat(scenario.untilS()).isEqualTo(60);
        assertThat(scenario.world().max()).isEqualTo(new ItemPosition(5000, 3000, 3000));
        assertThat(scenario.network().delayMs()).isEqualTo(15);
        assertThat(scenario.network().jitterMs()).isEqualTo(5);
        assertThat(scenario.network().rangeMm()).isNull();
        assertThat(scenario.stopWhen()).isEqualTo(Scenario.StopWhen.TIME);
        assertThat(scenario.robots()).hasSize(1);
        assertThat(scenario.robots().get(0).start().position()).isEqualTo(ItemPosition.of(1000, 500));
        assertThat(scenario.robots().get(0).app()).isEqualTo(dir.resolve("tour.jar").toAbsolutePath().normalize());
    }

    @Test
    void aMisspeltKeyIsReportedAtTheKeyNotAtTheEndOfItsObject() throws Exception {
        Path file = write("""
                {
                  "app": "tour.jar",
                  "robots": [
                    {"platform": "test-unicycle",
                     "start": [1000, 500],
                     "headng": 0.5,
                     "count": 1}
                  ],
                  "netwrok": {"delayMs": 5,
                              "loss": 0.1}
                }
                """);
        assertThatThrownBy(() -> new ScenarioLoader().load(file)).isInstanceOf(ScenarioException.class)
                .hasMessageEndingWith("s.json:6:6: robots[0]: unknown key 'headng'; known keys here: app, count, heading, "
                        + "layout, params, platform, radiusMm, spacingMm, start");
        Files.writeString(file, Files.readString(file).replace("headng", "heading"));
        assertThatThrownBy(() -> new ScenarioLoader().load(file))
                .hasMessageContaining("s.json:9:3: unknown key 'netwrok'");
    }

    @Test
    void aFileThatIsNotUtf8IsRefusedAtItsFirstBadByte() throws Exception {
        Path file = write("{\n  \"app\": \"tour.jar\",\n  \"name\": \"caf\u00e9 X\"\n}\n");
        byte[] bytes = Files.readAllBytes(file);
        int x = new String(bytes, java.nio.charset.StandardCharsets.UTF_8).indexOf('X') + 1; // é is two bytes
        bytes[x] = (byte) 0xC3; // the X becomes a lead byte followed by '"', which cannot continue it
        Files.write(file, bytes);
        assertThatThrownBy(() -> new ScenarioLoader().load(file))
                .hasMessageEndingWith("s.json:3:17: the file is not UTF-8 text: byte 0xC3 (at byte 40) cannot start "
                        + "or continue a character here");
    }

    @Test
    void layoutsPlaceEveryRobotInOrder() throws Exception {
        Scenario scenario = new ScenarioLoader().load(write("""
                {"app": "tour.jar", "seed": 3,
                 "robots": [
                   {"platform": "test-unicycle", "start": [4500, 2500], "heading": 1.5},
                   {"platform": "test-unicycle", "count": 6, "layout": "grid", "spacingMm": 700},
                   {"platform": "test-double-integrator", "count": 4, "layout": "circle", "radiusMm": 900,
                    "params": {"qdMm": 120}},
                   {"platform": "test-unicycle", "count": 5, "layout": "random"}
                 ]}"""));
        assertThat(scenario.robots()).hasSize(16).extracting(Scenario.RobotSpec::id)
                .containsExactly(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
        assertThat(scenario.robots().get(0).start().yawRad()).isEqualTo(1.5);
        assertThat(scenario.robots().get(2).start().position()).isEqualTo(ItemPosition.of(850, 150));
        assertThat(scenario.robots().get(7).parameters().qdMm()).isEqualTo(120);
        assertThat(scenario.robots().get(7).platform().name()).isEqualTo("test-double-integrator");
        for (Scenario.RobotSpec a : scenario.robots()) {
            for (Scenario.RobotSpec b : scenario.robots()) {
                if (a.id() < b.id()) {
                    assertThat(a.start().position().planarDistance(b.start().position()))
                            .isGreaterThanOrEqualTo(a.parameters().radiusMm() + b.parameters().radiusMm());
                }
            }
        }
    }

    @Test
    void ballsAndColumnsAreRoundObstaclesOfTheWorld() throws Exception {
        Scenario scenario = new ScenarioLoader().load(write("""
                {"app": "tour.jar",
                 "world": {"obstacles": [
                   {"type": "ball", "center": [2500, 1500, 1000], "radiusMm": 400},
                   {"type": "column", "center": [4000, 2000, 0], "radiusMm": 250.5}]},
                 "robots": [%s]}""".formatted(ROBOT)));
        assertThat(scenario.obstacles().items()).containsExactly(
                RoundObstacle.ball(new ItemPosition(2500, 1500, 1000), 400),
                RoundObstacle.column(new ItemPosition(4000, 2000, 0), 250.5));
    }

    static Stream<Arguments> malformed() {
        return Stream.of(
                Arguments.of("{\"app\": \"tour.jar\", \"robts\": []}",
                        "s.json:1:21: unknown key 'robts'; known keys here: app, environment, faults, inputs, name, "
                                + "network, record, robots, seed, stopWhen, until, world"),
                Arguments.of("{\"robots\": [" + ROBOT + "]}",
                        "s.json:1:1: missing key 'app'"),
                Arguments.of("{\"app\": \"tour.jar\", \"seed\": \"42\", \"robots\": [" + ROBOT + "]}",
                        "s.json:1:29: seed: expected an integer, found a string"),
                Arguments.of("{\"app\": \"tour.jar\", \"seed\": 4.5, \"robots\": [" + ROBOT + "]}",
                        "s.json:1:29: seed: expected an integer, found 4.5"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [" + ROBOT + "], \"until\": true}",
                        "s.json:1:95: until: expected a number, found a boolean"),
                Arguments.of("{\"app\": \"tour.jar\",\n \"robots\": [" + ROBOT + ",]}",
                        "s.json:2:65: invalid JSON: unexpected ']'"),
                Arguments.of("{\"app\": \"tour.jar\", \"until\": 5, \"until\": 9, \"robots\": [" + ROBOT + "]}",
                        "s.json:1:40: invalid JSON: the key 'until' is given twice in one object (which value would count?)"),
                Arguments.of("// a comment\n{\"app\": \"tour.jar\", \"robots\": [" + ROBOT + "]}",
                        "s.json:1:1: invalid JSON: unexpected '/'"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [" + ROBOT + "]",
                        "s.json:1:84: invalid JSON: the file ends before its JSON value does (was it cut short?)"),
                Arguments.of("{\"app\": \"missing.starl\", \"robots\": [" + ROBOT + "]}",
                        "s.json:1:9: app: no such file: missing.starl (looked for DIR/missing.starl)"),
                Arguments.of("{\"app\": \"tour.txt\", \"robots\": [" + ROBOT + "]}",
                        "s.json:1:9: app: 'tour.txt' is neither a .starl program nor a .jar"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [{\"platform\": \"irobot\", \"start\": [1, 2]}]}",
                        "s.json:1:45: robots[0].platform: unknown platform 'irobot'; known platforms: "
                                + "ardrone2, irobot-create, test-double-integrator, test-unicycle"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [{\"platform\": \"test-unicycle\"}]}",
                        "s.json:1:32: robots[0]: a robot needs a 'start' position, or a 'layout'"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [{\"platform\": \"test-unicycle\", \"count\": 400,"
                                + " \"layout\": \"grid\"}]}",
                        "s.json:1:86: robots[0].layout: a grid of 400 robots 600.0 mm apart does not fit in the "
                                + "world: only 40 fit (8 to a row)"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [{\"platform\": \"test-unicycle\", \"count\": 2,"
                                + " \"layout\": \"spiral\"}]}",
                        "s.json:1:84: robots[0].layout: unknown layout 'spiral'; known layouts: random, grid, circle"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [" + ROBOT + ", " + ROBOT + "]}",
                        "s.json:1:85: robots[1]: the robot at (1000, 500, 0) overlaps the robot at (1000, 500, 0)"),
                Arguments.of("{\"app\": \"tour.jar\", \"world\": {\"obstacles\": [{\"type\": \"box\", \"min\": [900, 400, 0],"
                                + " \"max\": [1100, 600, 100]}]}, \"robots\": [" + ROBOT + "]}",
                        "s.json:1:161: robots[0].start: the robot at (1000, 500, 0) overlaps an obstacle"),
                Arguments.of("{\"app\": \"tour.jar\", \"world\": {\"obstacles\": [{\"type\": \"cylinder\"}]}, \"robots\": ["
                                + ROBOT + "]}",
                        "s.json:1:54: world.obstacles[0].type: unknown obstacle type 'cylinder'; known types: box, polygon, "
                                + "ball, column"),
                Arguments.of("{\"app\": \"tour.jar\", \"world\": {\"obstacles\": [{\"type\": \"ball\", \"center\": [0, 0, 0],"
                                + " \"radiusMm\": -5}]}, \"robots\": [" + ROBOT + "]}",
                        "s.json:1:95: world.obstacles[0].radiusMm: must be a number of millimetres from 0 to "
                                + "1,000,000,000, not -5.0"),
                Arguments.of("{\"app\": \"tour.jar\", \"world\": {\"obstacles\": [{\"type\": \"column\", \"center\": [0, 0, 0],"
                                + " \"radiusMm\": 1e999}]}, \"robots\": [" + ROBOT + "]}",
                        "s.json:1:97: world.obstacles[0].radiusMm: a number too large to be finite; every number of a "
                                + "scenario is finite"),
                Arguments.of("{\"app\": \"tour.jar\", \"world\": {\"obstacles\": [{\"type\": \"column\", \"center\": [0, 0]}]},"
                                + " \"robots\": [" + ROBOT + "]}",
                        "s.json:1:45: world.obstacles[0]: a column needs 'center' and 'radiusMm'"),
                Arguments.of("{\"app\": \"tour.jar\", \"world\": {\"obstacles\": [{\"type\": \"ball\", \"center\": [0, 0],"
                                + " \"radiusMm\": 5}]}, \"robots\": [" + ROBOT + "]}",
                        "s.json:1:72: world.obstacles[0].center: a point is [x, y, z] in millimetres"),
                Arguments.of("{\"app\": \"tour.jar\", \"world\": {\"obstacles\": [{\"type\": \"ball\", \"center\": [0, 0, 0],"
                                + " \"radiusMm\": 5, \"zmax\": 100}]}, \"robots\": [" + ROBOT + "]}",
                        "s.json:1:106: world.obstacles[0].zmax: a ball has 'center' and 'radiusMm' only; 'zmax' is for "
                                + "polygons"),
                Arguments.of("{\"app\": \"tour.jar\", \"world\": {\"obstacles\": [{\"type\": \"box\", \"min\": [0, 0, 0],"
                                + " \"max\": [1, 1, 1], \"radiusMm\": 100}]}, \"robots\": [" + ROBOT + "]}",
                        "s.json:1:109: world.obstacles[0].radiusMm: a box has 'min' and 'max' only; 'radiusMm' is for "
                                + "balls and columns"),
                Arguments.of("{\"app\": \"tour.jar\", \"world\": {\"obstacles\": [{\"type\": \"column\", \"center\": [1000, 900, 0],"
                                + " \"radiusMm\": 300}]}, \"robots\": [" + ROBOT + "]}",
                        "s.json:1:160: robots[0].start: the robot at (1000, 500, 0) overlaps an obstacle"),
                Arguments.of("{\"app\": \"tour.jar\", \"world\": {\"obstacles\": [{\"type\": \"polygon\", \"points\": [[0, 0],"
                                + " [1, 1]]}]}, \"robots\": [" + ROBOT + "]}",
                        "s.json:1:75: world.obstacles[0].points: a polygon needs at least 3 points"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [" + ROBOT + "], \"network\": {\"delayMs\": 1e400}}",
                        "s.json:1:109: network.delayMs: a number too large to be finite; every number of a scenario is finite"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [{\"platform\": \"test-unicycle\", \"start\": [1000, 500],"
                                + " \"heading\": -1e400}]}",
                        "s.json:1:95: robots[0].heading: a number too large to be finite; every number of a scenario is finite"),
                Arguments.of("null", "s.json:1:1: a scenario is a JSON object, not null"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [" + ROBOT + ", {\"platform\": \"test-unicycle\","
                                + " \"start\": [2000, 500]}], \"faults\": [{\"at\": 1, \"kind\": \"partition\","
                                + " \"until\": 2, \"groups\": [[0], null]}]}",
                        "s.json:1:209: faults[0].groups[1]: a group is a list of robot ids, not null"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [" + ROBOT + "], \"environment\": {\"sensingRangeMm\": -5}}",
                        "s.json:1:120: environment.sensingRangeMm: must be a positive number of millimetres, at most "
                                + "1,000,000,000, not -5.0 (leave it out for no limit)"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [" + ROBOT + "], \"network\": {\"loss\": 1.5}}",
                        "s.json:1:106: network.loss: must be a probability between 0 and 1, not 1.5"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [" + ROBOT + "], \"network\": {\"delayMs\": 5,"
                                + " \"jitterMs\": 9}}",
                        "s.json:1:124: network.jitterMs: must lie between 0 and delayMs (5.0), not 9.0"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [" + ROBOT + "], \"faults\": [{\"at\": 3, \"kind\": \"crash\","
                                + " \"robot\": 7}]}",
                        "s.json:1:133: faults[0].robot: there is no robot 7; robots are 0..0"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [" + ROBOT + "], \"faults\": [{\"at\": 3, \"kind\":"
                                + " \"partition\", \"until\": 2, \"groups\": [[0], []]}]}",
                        "s.json:1:137: faults[0].until: a partition needs an 'until' later than its 'at'"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [" + ROBOT + "], \"faults\": [{\"at\": 3, \"kind\": \"melt\"}]}",
                        "s.json:1:115: faults[0].kind: unknown fault 'melt'; known faults: crash, partition"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [" + ROBOT + "], \"stopWhen\": \"never\"}",
                        "s.json:1:98: stopWhen: unknown stop condition 'never'; known: allDone, time"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [{\"platform\": \"test-unicycle\", \"start\": [1000, 500],"
                                + " \"params\": {\"qdMm\": -1}}]}",
                        "s.json:1:103: robots[0].params.qdMm: must be a positive number of millimetres, at most "
                                + "1,000,000,000, not -1.0"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [{\"platform\": \"test-unicycle\", \"start\": [1000, 500],"
                                + " \"params\": {\"qd\": 50}}]}",
                        "s.json:1:95: robots[0].params: unknown key 'qd'; known keys here: dtS, qdMm, radiusMm"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": []}",
                        "s.json:1:31: robots: a scenario needs at least one robot"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [" + ROBOT + "], \"network\": {\"delayMs\": -5}}",
                        "s.json:1:109: network.delayMs: must be a number of milliseconds from 0 to 3,600,000, "
                                + "not -5.0"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [" + ROBOT + "], \"network\": {\"delayMs\": "
                        + "20, \"jitterMs\": -1}}",
                        "s.json:1:125: network.jitterMs: must lie between 0 and delayMs (20.0), not -1.0"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [" + ROBOT + "], \"network\": {\"duplicate\": -0.1}}",
                        "s.json:1:111: network.duplicate: must be a probability between 0 and 1, not -0.1"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [" + ROBOT + "], \"network\": {\"rangeMm\": 0}}",
                        "s.json:1:109: network.rangeMm: must be a positive distance in millimetres, at most "
                                + "1,000,000,000, or null for no limit; not 0.0"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [" + ROBOT + "], \"environment\": {\"windMps\": -1}}",
                        "s.json:1:113: environment.windMps: must not be negative (set windDirectionDeg for the "
                                + "direction)"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [" + ROBOT + "], \"environment\": "
                        + "{\"windMps\": 1e400}}",
                        "s.json:1:113: environment.windMps: a number too large to be finite; every number of a "
                                + "scenario is finite"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [" + ROBOT + "], \"environment\": {\"gustMps\": 60}}",
                        "s.json:1:113: environment.gustMps: must be a number of metres per second from 0 to 50, "
                                + "not 60.0"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [" + ROBOT + "], \"environment\": "
                        + "{\"windDirectionDeg\": 400}}",
                        "s.json:1:122: environment.windDirectionDeg: must be a number of degrees from -360 to "
                                + "360, not 400.0"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [" + ROBOT + "], \"environment\": "
                        + "{\"positionNoiseMm\": 1e400}}",
                        "s.json:1:121: environment.positionNoiseMm: a number too large to be finite; every "
                                + "number of a scenario is finite"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [" + ROBOT + "], \"environment\": "
                        + "{\"positionNoiseMm\": 20000}}",
                        "s.json:1:121: environment.positionNoiseMm: must be a number of millimetres from 0 to "
                                + "10,000, not 20000.0"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [" + ROBOT + "], \"until\": 1e8}",
                        "s.json:1:95: until: must be a positive number of seconds, at most 10,000,000, not 1.0E8"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [" + ROBOT + "], \"faults\": [{\"at\": -1, "
                        + "\"kind\": \"crash\", \"robot\": 0}]}",
                        "s.json:1:104: faults[0].at: must be a number of seconds from 0 to 10,000,000, not -1.0"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [{\"platform\": \"test-unicycle\", \"start\": "
                        + "[1000, 500], \"heading\": 90}]}",
                        "s.json:1:95: robots[0].heading: must be an angle in radians from -4π to 4π, not 90.0 "
                                + "(degrees?)"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [{\"platform\": \"test-unicycle\", \"start\": "
                        + "[1e10, 500]}]}",
                        "s.json:1:72: robots[0].start[0]: a coordinate must be a number of millimetres from "
                                + "-1,000,000,000 to 1,000,000,000, not 1.0E10"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [{\"platform\": \"test-unicycle\", \"count\": "
                        + "4, \"layout\": \"grid\", \"spacingMm\": 0}]}",
                        "s.json:1:105: robots[0].spacingMm: must be a positive number of millimetres, at most "
                                + "1,000,000,000, not 0.0"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [{\"platform\": \"test-unicycle\", \"count\": "
                        + "4, \"layout\": \"grid\", \"spacingMm\": -300}]}",
                        "s.json:1:105: robots[0].spacingMm: must be a positive number of millimetres, at most "
                                + "1,000,000,000, not -300.0"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [{\"platform\": \"test-unicycle\", \"count\": "
                        + "4, \"layout\": \"circle\", \"radiusMm\": -5}]}",
                        "s.json:1:106: robots[0].radiusMm: must be a positive number of millimetres, at most "
                                + "1,000,000,000, not -5.0"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [{\"platform\": \"test-unicycle\", \"count\": "
                        + "-1, \"layout\": \"grid\"}]}",
                        "s.json:1:71: robots[0].count: must be a whole number of robots from 1 to 10,000, not -1"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [{\"platform\": \"test-unicycle\", \"count\": "
                        + "0, \"layout\": \"grid\"}]}",
                        "s.json:1:71: robots[0].count: must be a whole number of robots from 1 to 10,000, not 0"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [{\"platform\": \"test-unicycle\", \"count\": "
                        + "2.5, \"layout\": \"grid\"}]}",
                        "s.json:1:71: robots[0].count: expected an integer, found 2.5"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [{\"platform\": \"test-unicycle\", \"count\": "
                        + "10000000000, \"layout\": \"grid\"}]}",
                        "s.json:1:71: robots[0].count: must be a whole number of robots from 1 to 10,000, not "
                                + "10000000000"),
                Arguments.of("{\"app\": \"tour.jar\", \"robots\": [{\"platform\": \"test-unicycle\", \"start\": "
                        + "[1000, 500], \"params\": {\"dtS\": 0}}]}",
                        "s.json:1:102: robots[0].params.dtS: must be a positive number of seconds, at most "
                                + "10,000,000, not 0.0"),
                Arguments.of("{\"app\": \"a\\u0000b.starl\", \"robots\": [" + ROBOT + "]}",
                        "s.json:1:9: app: not a file name this system can open: Nul character not allowed"),
                Arguments.of("{\"app\": \"tour.jar\", \"record\": [\"loc\", \"x y\"], \"robots\": [" + ROBOT + "]}",
                        "s.json:1:39: record[1]: must be the name of a program variable (a letter or _, then letters, "
                                + "digits and _), not \"x y\""),
                Arguments.of("{\"app\": \"tour.jar\", \"record\": [\"loc\", \"loc\"], \"robots\": [" + ROBOT + "]}",
                        "s.json:1:39: record[1]: 'loc' is named twice"),
                Arguments.of("", "s.json:1:1: the file is empty; a scenario is a JSON object"));
    }

    @ParameterizedTest(name = "{1}")
    @MethodSource("malformed")
    void malformedScenariosSayExactlyWhatAndWhere(String json, String expected) throws IOException {
        Path file = write(json);
        String message = expected.replace("s.json", file.toString()).replace("DIR", dir.toAbsolutePath().toString());
        assertThatThrownBy(() -> new ScenarioLoader().load(file)).isInstanceOf(ScenarioException.class)
                .hasMessage(message);
    }

    @Test
    void aMissingFileIsNamed() {
        Path missing = dir.resolve("nope.json");
        assertThatThrownBy(() -> new ScenarioLoader().load(missing)).hasMessage(missing + ": no such file");
    }
}
