package org.starl.sim.scenario;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;

import java.io.IOException;
import java.io.RandomAccessFile;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Scenarios of hostile size: each is refused, where it goes beyond its limit, before anything of
 * its size is built, and quickly; a large layout that fits is placed quickly.
 */
class ScenarioLimitsTest {
    private static final Duration QUICKLY = Duration.ofSeconds(20);
    private static final String ROBOT = "{\"platform\": \"test-unicycle\", \"start\": [1000, 500]}";

    @TempDir
    Path dir;

    private Path write(String json) throws IOException {
        Files.writeString(dir.resolve("tour.jar"), "not really a jar; the loader only checks it exists");
        Path file = dir.resolve("s.json");
        Files.writeString(file, json);
        return file;
    }

    private void refused(Path file, String expected) {
        String message = expected.replace("s.json", file.toString());
        assertTimeoutPreemptively(QUICKLY, () -> assertThatThrownBy(() -> new ScenarioLoader().load(file))
                .isInstanceOf(ScenarioException.class).hasMessage(message));
    }

    @Test
    void aFileLargerThan16MiBIsRefusedFromItsSizeBeforeItIsRead() throws IOException {
        Path file = dir.resolve("s.json");
        // A sparse file: were it read, 16 MiB of zeros would not even be UTF-8 JSON.
        try (RandomAccessFile huge = new RandomAccessFile(file.toFile(), "rw")) {
            huge.setLength(ScenarioLimits.MAX_FILE_BYTES + 1);
        }
        refused(file, "s.json: the file has 16,777,217 bytes; a scenario has at most 16,777,216 (16 MiB)");
    }

    @Test
    void aBillionRobotsAreRefusedFromTheCountBeforeAnyIsPlaced() throws IOException {
        refused(write("""
                {"app": "tour.jar", "world": {"max": [1e9, 1e9, 3000]},
                 "robots": [{"platform": "test-unicycle", "count": 1000000000, "layout": "grid"}]}"""),
                "s.json:2:52: robots[0].count: must be a whole number of robots from 1 to 10,000, not 1000000000");
    }

    @Test
    void theRobotsOfAllEntriesTogetherAreLimited() throws IOException {
        refused(write("""
                {"app": "tour.jar", "world": {"max": [1e9, 1e9, 3000]},
                 "robots": [{"platform": "test-unicycle", "count": 6000, "layout": "grid"},
                            {"platform": "test-unicycle", "count": 4000, "layout": "random"},
                            {"platform": "test-unicycle", "start": [100, 100]}]}"""),
                "s.json:4:13: robots[2]: makes 10,001 robots in all; a scenario has at most 10,000");
    }

    @Test
    void aRandomLayoutThatCannotFitIsRefusedAtOnce() throws IOException {
        // 10,000 discs 450 mm across cannot lie in a 10 m square, however they are packed.
        refused(write("""
                {"app": "tour.jar", "world": {"max": [10000, 10000, 3000]},
                 "robots": [{"platform": "test-unicycle", "count": 10000, "layout": "random"}]}"""),
                "s.json:2:69: robots[0].layout: 10,000 robots do not fit at random at least 3 radii (450.0 mm) apart: "
                        + "the world's floor holds at most 587 however they are placed");
    }

    @Test
    void tenThousandRobotsAreLaidOutAtRandomQuickly() throws Exception {
        Path file = write("""
                {"app": "tour.jar", "world": {"max": [100000, 100000, 3000]},
                 "robots": [{"platform": "test-unicycle", "count": 9999, "layout": "random"}, %s]}""".formatted(ROBOT));
        Scenario scenario = assertTimeoutPreemptively(QUICKLY, () -> new ScenarioLoader().load(file));
        assertThat(scenario.robots()).hasSize(10_000);
        assertThat(scenario.robots().get(9_999).start().position().x()).isEqualTo(1000);
    }

    @Test
    void nestingDeeperThan32LevelsIsRefusedWhereItGoesTooDeep() throws IOException {
        String deep = "[".repeat(40) + "]".repeat(40);
        refused(write("{\"app\": \"tour.jar\", \"inputs\": {\"waypoints\": " + deep + "}}"),
                "s.json:1:75: inputs.waypoints" + "[0]".repeat(30) + ": nests deeper than 32 levels");
    }

    @Test
    void aStringLongerThanOneMebibyteIsRefused() throws IOException {
        String name = "x".repeat(ScenarioLimits.MAX_STRING_CHARS + 1);
        refused(write("{\"app\": \"tour.jar\",\n \"name\": \"" + name + "\", \"robots\": [" + ROBOT + "]}"),
                "s.json:2:10: name: a string longer than 1,048,576 characters");
    }

    @Test
    void aNumberOrAKeyTooLongIsRefused() throws IOException {
        refused(write("{\"app\": \"tour.jar\", \"seed\": " + "9".repeat(101) + "}"),
                "s.json:1:29: seed: a number longer than 100 characters");
        refused(write("{\"app\": \"tour.jar\", \"" + "k".repeat(1001) + "\": 1}"),
                "s.json:1:1028: a key longer than 1,000 characters");
    }

    @Test
    void moreWayPointsThanTheLimitAreRefusedAtTheFirstOneTooMany() throws IOException {
        StringBuilder points = new StringBuilder();
        for (int i = 0; i <= ScenarioLimits.MAX_WAYPOINTS; i++) {
            points.append(i == 0 ? "" : ",\n").append("[1000, 1000]");
        }
        refused(write("{\"app\": \"tour.jar\", \"robots\": [" + ROBOT + "], \"inputs\": {\"waypoints\": [\n" + points + "]}}"),
                "s.json:10002:1: inputs.waypoints: more than 10,000 way-points; a scenario has at most 10,000");
    }

    @Test
    void moreObstaclesOrCornersThanTheLimitAreRefused() throws IOException {
        String box = "{\"type\": \"box\", \"min\": [0, 0, 0], \"max\": [1, 1, 1]}";
        refused(write("{\"app\": \"tour.jar\", \"world\": {\"obstacles\": [" + (box + ",").repeat(1000) + box + "]}}"),
                "s.json:1:52045: world.obstacles: more than 1,000 obstacles; a scenario has at most 1,000");
        refused(write("{\"app\": \"tour.jar\", \"world\": {\"obstacles\": [{\"type\": \"polygon\", \"points\": ["
                        + "[0, 0],".repeat(1000) + "[1, 1]]}]}}"),
                "s.json:1:7076: world.obstacles[0].points: more than 1,000 corners of a polygon; a scenario has at most "
                        + "1,000");
    }

    @Test
    void moreThanAMillionValuesAreRefused() throws IOException {
        // 400 polygons of 1,000 corners: each corner is 3 values (the pair and its two numbers).
        String polygon = "{\"type\": \"polygon\", \"points\": [" + "[0,0],".repeat(999) + "[0,0]]}";
        Path file = write("{\"app\": \"tour.jar\", \"world\": {\"obstacles\": [" + (polygon + ",").repeat(399) + polygon
                + "]}}");
        assertTimeoutPreemptively(QUICKLY, () -> assertThatThrownBy(() -> new ScenarioLoader().load(file))
                .hasMessageStartingWith(file + ":1:")
                .hasMessageEndingWith(": world.obstacles[332].points[999]: more than 1,000,000 values (numbers, "
                        + "strings, booleans, nulls, arrays and objects); a scenario holds at most 1,000,000"));
    }
}
