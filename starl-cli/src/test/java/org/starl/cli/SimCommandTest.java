package org.starl.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class SimCommandTest {
    private static final Path EXAMPLES = Path.of("..", "examples").toAbsolutePath().normalize();

    @TempDir
    Path dir;



    @Test
    void runsTheWallTourAndWritesATraceThatChecks() throws Exception {
        Path trace = dir.resolve("out/tour.jsonl");
        CliRun sim = CliRun.of("sim", EXAMPLES.resolve("wall-tour.json").toString(), "--trace", trace.toString());
        assertThat(sim.exitCode()).as(sim.err()).isZero();
        assertThat(sim.out()).contains("wall-tour: ").contains("ended by allDone").contains("irobot-create")
                .contains("radio: ");
        List<String> lines = Files.readAllLines(trace);
        assertThat(lines.get(lines.size() - 1)).contains("\"reason\":\"allDone\"");
        CliRun check = CliRun.of("check", trace.toString());
        assertThat(check.exitCode()).isZero();
        assertThat(check.out()).contains("D1, D2, F1, F2 and A1 hold");
    }

    @Test
    void aBadScenarioIsExit65WithItsLocation() throws Exception {
        Path scenario = dir.resolve("bad.json");
        Files.writeString(scenario, "{\"app\": \"nope.starl\", \"robots\": []}");
        CliRun sim = CliRun.of("sim", scenario.toString());
        assertThat(sim.exitCode()).isEqualTo(65);
        assertThat(sim.err()).startsWith(scenario + ":1:9: app: no such file: nope.starl");
    }

    @Test
    void aProgramWithErrorsIsExit65WithTheCompilersDiagnostics() throws Exception {
        Files.writeString(dir.resolve("broken.starl"), "x: Int = \"text\"\n");
        Path scenario = dir.resolve("s.json");
        Files.writeString(scenario, "{\"app\": \"broken.starl\", \"robots\": [{\"platform\": \"irobot-create\", "
                + "\"start\": [1000, 1000]}]}");
        CliRun sim = CliRun.of("sim", scenario.toString());
        assertThat(sim.exitCode()).isEqualTo(65);
        assertThat(sim.err()).contains("broken.starl:1:").contains("error:");
    }

    @Test
    void aBillionRobotsAreExit65WithTheLocationOfTheCountAtOnce() throws Exception {
        Path scenario = dir.resolve("huge.json");
        Files.writeString(scenario, """
                {"app": "%s", "world": {"max": [1e9, 1e9, 3000]},
                 "robots": [{"platform": "irobot-create", "count": 1000000000, "layout": "grid"}]}"""
                .formatted(EXAMPLES.resolve("../apps/patrol/patrol.starl").normalize()));
        CliRun sim = assertTimeoutPreemptively(Duration.ofSeconds(30), () -> CliRun.of("sim", scenario.toString()));
        assertThat(sim.exitCode()).isEqualTo(65);
        assertThat(sim.err()).isEqualTo(scenario + ":2:52: robots[0].count: must be a whole number of robots from 1 "
                + "to 10,000, not 1000000000\n");
    }

    @Test
    void aRunOfMoreThanTwoSecondsTellsItsProgressOnStderrOnly() throws Exception {
        Path scenario = dir.resolve("patrol.json");
        Files.writeString(scenario, """
                {"app": "%s", "robots": [{"platform": "irobot-create", "start": [1000, 1000]}]}"""
                .formatted(EXAMPLES.resolve("../apps/patrol/patrol.starl").normalize()));
        Path trace = dir.resolve("patrol.jsonl");
        // Paced to 10 times real time: 3 s of wall time, one line of progress (not a terminal) at 2 s.
        CliRun sim = CliRun.of("sim", scenario.toString(), "--until", "30", "--speed", "10", "--trace", trace.toString());
        assertThat(sim.exitCode()).as(sim.err()).isZero();
        assertThat(sim.err()).containsPattern("(?m)^sim:  +[0-9.]+ / 30\\.0 s  [0-9]+x  1 robot  [0-9,]+ messages$");
        assertThat(sim.out()).startsWith("patrol: 30.0 s of virtual time in ").doesNotContain("sim:")
                .doesNotContain("messages\n");
        assertThat(Files.readString(trace)).doesNotContain("sim:").doesNotContain(" robot ");
    }

    @Test
    void badOptionsAreUsageErrors() {
        assertThat(CliRun.of("sim", EXAMPLES.resolve("wall-tour.json").toString(), "--speed", "-2").exitCode()).isEqualTo(64);
        assertThat(CliRun.of("sim", EXAMPLES.resolve("wall-tour.json").toString(), "--until", "0").exitCode()).isEqualTo(64);
        CliRun forever = CliRun.of("sim", EXAMPLES.resolve("wall-tour.json").toString(), "--until", "1e300");
        assertThat(forever.exitCode()).isEqualTo(64);
        assertThat(forever.err()).isEqualTo("starl sim: --until must be a positive number of seconds, at most 10,000,000, "
                + "not 1.0E300\n");
        assertThat(CliRun.of("sim").exitCode()).isEqualTo(64);
    }

    @Test
    void checkReportsAnUnreadableTraceAs65() throws Exception {
        Path trace = dir.resolve("t.jsonl");
        Files.writeString(trace, "not json\n");
        CliRun check = CliRun.of("check", trace.toString());
        assertThat(check.exitCode()).isEqualTo(65);
        assertThat(check.err()).startsWith(trace + ":1:");
    }
}
