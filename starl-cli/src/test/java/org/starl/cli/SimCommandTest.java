package org.starl.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.TimeUnit;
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
        assertThat(sim.err()).contains("broken.starl:1:").contains("error[T01]: cannot assign a value of type String");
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
        // Paced to 10 times real time: 6 s of wall time. Not a terminal, so a line of progress at 2 s and every 5 s
        // after; a run longer than 5 s has one of them within it however long loading and compiling took.
        CliRun sim = CliRun.of("sim", scenario.toString(), "--until", "60", "--speed", "10", "--trace", trace.toString());
        assertThat(sim.exitCode()).as(sim.err()).isZero();
        assertThat(sim.err()).containsPattern("(?m)^sim:  +[0-9.]+ / 60\\.0 s  [0-9]+x  1 robot  [0-9,]+ messages$");
        assertThat(sim.out()).startsWith("patrol: 60.0 s of virtual time in ").doesNotContain("sim:")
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
        CliRun noThreads = CliRun.of("sim", EXAMPLES.resolve("wall-tour.json").toString(), "--threads", "0");
        assertThat(noThreads.exitCode()).isEqualTo(64);
        assertThat(noThreads.err()).isEqualTo("starl sim: --threads must be between 1 and 256, not 0\n");
    }

    @Test
    void theSameRunOnOneAndOnThreeThreadsWritesTheSameTrace() throws Exception {
        Path one = dir.resolve("one.jsonl");
        Path three = dir.resolve("three.jsonl");
        String race = EXAMPLES.resolve("waypoint-race.json").toString();
        CliRun first = CliRun.of("sim", race, "--until", "20", "--threads", "1", "--trace", one.toString());
        CliRun second = CliRun.of("sim", race, "--until", "20", "--threads", "3", "--trace", three.toString());
        assertThat(first.exitCode()).as(first.err()).isZero();
        assertThat(second.exitCode()).as(second.err()).isZero();
        assertThat(Files.readAllBytes(three)).isEqualTo(Files.readAllBytes(one));
        assertThat(Files.readAllLines(one)).hasSizeGreaterThan(1_000);
    }

    @Test
    void checkReportsAnUnreadableTraceAs65() throws Exception {
        Path trace = dir.resolve("t.jsonl");
        Files.writeString(trace, "not json\n");
        CliRun check = CliRun.of("check", trace.toString());
        assertThat(check.exitCode()).isEqualTo(65);
        assertThat(check.err()).startsWith(trace + ":1:");
    }

    private static final Path SCHEMA = Path.of("src/test/resources/schema").toAbsolutePath();

    @Test
    void failOnErrorsFailsARunInWhichAProgramStoppedOnARunTimeError() {
        // bad-day's programs read past the end of their inputs once the planner gave up.
        String badDay = SCHEMA.resolve("bad-day.json").toString();
        CliRun quiet = CliRun.of("sim", badDay, "--until", "15");
        assertThat(quiet.exitCode()).as("without --fail-on the run finished: exit 0").isZero();
        assertThat(quiet.out()).contains("run-time error");

        CliRun failing = CliRun.of("sim", badDay, "--until", "15", "--fail-on", "errors");
        assertThat(failing.exitCode()).isEqualTo(1);
        assertThat(failing.out()).containsPattern("--fail-on errors: [0-9] programs? stopped on a run-time error: fail\n")
                .endsWith("sim: failed (--fail-on errors), exit 1\n");
    }

    @Test
    void failOnViolationsChecksTheRunsOwnTraceAndPassesARunThatHolds() throws Exception {
        CliRun holds = CliRun.of("sim", EXAMPLES.resolve("wall-tour.json").toString(), "--until", "20",
                "--fail-on", "errors,violations");
        assertThat(holds.exitCode()).as(holds.out() + holds.err()).isZero();
        assertThat(holds.out()).contains("--fail-on errors: no program stopped on a run-time error\n")
                .endsWith("--fail-on violations: D1, D2, F1, F2 and A1 hold\n");

        // A robot asked to stay where it is crashes before d_t has passed: done is never set, a D2 violation.
        Files.writeString(dir.resolve("still.starl"), """
                loc: enum{go, wait} = go

                go()
                    pre loc == go
                    eff doReachAvoid(getPos(), getObstacles())
                        loc = wait
                """);
        Path crash = Files.writeString(dir.resolve("crash.json"), """
                {"name": "crash-at-target", "app": "still.starl", "until": 5,
                 "robots": [{"platform": "irobot-create", "start": [1000, 1000]}],
                 "faults": [{"at": 0.5, "kind": "crash", "robot": 0}]}""");
        CliRun violated = CliRun.of("sim", crash.toString(), "--fail-on", "violations");
        assertThat(violated.exitCode()).isEqualTo(1);
        assertThat(violated.out()).contains("  robot 0: D2 at 1.0 s: ")
                .contains("--fail-on violations: 1 violation of D1-A1: fail\n");
    }

    @Test
    void jsonIsTheWholeSummaryAsOneObject() throws Exception {
        Path trace = dir.resolve("t.jsonl");
        CliRun sim = CliRun.of("sim", EXAMPLES.resolve("swap-creates.json").toString(), "--until", "5", "--json",
                "--trace", trace.toString(), "--fail-on", "errors");
        assertThat(sim.exitCode()).as(sim.err()).isZero();
        assertThat(sim.out().strip().lines()).hasSize(1);
        com.fasterxml.jackson.databind.JsonNode summary = new com.fasterxml.jackson.databind.ObjectMapper()
                .readTree(sim.out());
        assertThat(summary.get("scenario").asText()).isEqualTo("swap-creates");
        assertThat(summary.get("endS").asDouble()).isEqualTo(5);
        assertThat(summary.get("reason").asText()).isEqualTo("until");
        assertThat(summary.get("robots")).hasSize(8);
        assertThat(summary.at("/robots/0/platform").asText()).isEqualTo("irobot-create");
        assertThat(summary.at("/robots/0/calls").asInt()).isEqualTo(1);
        assertThat(summary.at("/robots/0/stopReason").isNull()).isTrue();
        assertThat(summary.at("/radio/sent").asLong()).isPositive();
        assertThat(summary.at("/closestRobots/robots")).hasSize(2);
        assertThat(summary.get("traceLines").asLong()).isEqualTo(Files.readAllLines(trace).size());
        assertThat(summary.at("/failOn/asked/0").asText()).isEqualTo("errors");
        assertThat(summary.at("/failOn/failed").asBoolean()).isFalse();
        assertThat(summary.at("/failOn/violations").isNull()).as("not asked for").isTrue();
    }

    @Test
    void logEchoesTheProgramsLogLinesOnStderrWithRobotAndTime() throws Exception {
        CliRun sim = CliRun.of("sim", EXAMPLES.resolve("swap-creates.json").toString(), "--log");
        assertThat(sim.exitCode()).as(sim.err()).isZero();
        // The swap logs "arrived at T s" when a robot arrives, once per robot.
        assertThat(sim.err().lines().filter(line -> line.startsWith("log ")))
                .hasSize(8)
                .allMatch(line -> line.matches("log +[0-9]+\\.[0-9]{3} s  robot [0-7]: arrived at [0-9.]+ s"));
        assertThat(sim.out()).doesNotContain("arrived at");
        assertThat(CliRun.of("sim", EXAMPLES.resolve("swap-creates.json").toString()).err()).doesNotContain("arrived");
    }

    @Test
    void ctrlCEndsTheRunWithTheWholeSummaryAndExit130() throws Exception {
        Path trace = dir.resolve("interrupted.jsonl");
        Path java = Path.of(System.getProperty("java.home"), "bin", "java");
        Process child = new ProcessBuilder(java.toString(), "-cp", System.getProperty("java.class.path"),
                StarlCommand.class.getName(), "sim", EXAMPLES.resolve("swap-creates.json").toString(), "--speed", "1",
                "--trace", trace.toString())
                .redirectOutput(dir.resolve("out.txt").toFile()).redirectError(dir.resolve("err.txt").toFile()).start();
        // Once the run is under way (its trace's first buffer is out: the header and the robots'
        // first moves), Ctrl-C: at real time the swap takes far longer than that.
        await("the robots' first moves in the trace").atMost(Duration.ofSeconds(60)).pollInterval(Duration.ofMillis(100))
                .until(() -> {
                    assertThat(child.isAlive()).as("the run goes on until interrupted").isTrue();
                    return Files.exists(trace) && Files.size(trace) >= 4_000;
                });
        Process kill = new ProcessBuilder("kill", "-INT", Long.toString(child.pid())).start();
        assertThat(kill.waitFor()).isZero();
        assertThat(child.waitFor(60, TimeUnit.SECONDS)).isTrue();
        String out = Files.readString(dir.resolve("out.txt"));
        assertThat(child.exitValue()).as(out + Files.readString(dir.resolve("err.txt"))).isEqualTo(130);
        assertThat(out).contains("ended by interrupted").contains("    7  irobot-create").contains("radio: ")
                .contains("trace: ").containsPattern("interrupted by Ctrl-C: the summary and the trace are complete up "
                        + "to [0-9.]+ s\n$");
        List<String> lines = Files.readAllLines(trace);
        assertThat(lines.get(lines.size() - 1)).contains("\"reason\":\"interrupted\"");
    }
}
