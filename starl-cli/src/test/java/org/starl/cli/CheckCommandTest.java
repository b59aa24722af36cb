package org.starl.cli;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code starl check}'s gap report and {@code --max-overlap} on hand-written traces: what it prints, how it exits. */
class CheckCommandTest {
    private static final String HEADER = "{\"ev\":\"meta\",\"format\":\"starl-trace/1\",\"scenario\":\"two\",\"seed\":1,"
            + "\"robots\":[{\"id\":0,\"platform\":\"irobot-create\",\"qdMm\":50,\"dtS\":1,\"radiusMm\":150,\"dims\":2},"
            + "{\"id\":1,\"platform\":\"irobot-create\",\"qdMm\":50,\"dtS\":1,\"radiusMm\":150,\"dims\":2}]}";

    @TempDir
    Path dir;

    private static String pos(double t, int robot, double x) {
        return "{\"ev\":\"pos\",\"t\":" + t + ",\"robot\":" + robot + ",\"x\":" + x + ",\"y\":0,\"z\":0,\"yaw\":0}";
    }

    /** Robot 1 comes within 100 mm of robot 0, overlaps it by 10, then 20 mm, and backs off. */
    private Path overlapping() throws Exception {
        return write(pos(0, 0, 0), pos(0, 1, 400), pos(1, 1, 320), pos(2, 1, 290), pos(3, 1, 280), pos(4, 1, 310),
                "{\"ev\":\"end\",\"t\":5,\"reason\":\"until\"}");
    }

    private Path write(String... lines) throws Exception {
        Path file = dir.resolve("trace.jsonl");
        Files.writeString(file, HEADER + "\n" + String.join("\n", lines) + "\n");
        return file;
    }

    @Test
    void reportsTheSmallestGapAndTheOverlapsAfterTheSemanticsWithoutFailing() throws Exception {
        CliRun check = CliRun.of("check", overlapping().toString());
        assertThat(check.exitCode()).as(check.err()).isZero();
        assertThat(check.out()).isEqualTo("""
                two: 2 robots, 5.0 s: D1, D2, F1, F2 and A1 hold
                smallest gap between robots (from the recorded fixes, sensor noise included): -20.000 mm, robots 0 and 1 at 3.000 s
                overlaps (gap < 0): 1, deepest 20.000 mm:
                  robots 0 and 1 from 2.000 s to 4.000 s, deepest 20.000 mm at 3.000 s
                """);
    }

    @Test
    void anOverlapDeeperThanMaxOverlapFailsWithStatusOne() throws Exception {
        Path trace = overlapping();
        CliRun deeper = CliRun.of("check", trace.toString(), "--max-overlap", "10");
        assertThat(deeper.exitCode()).isEqualTo(1);
        assertThat(deeper.out()).contains("D1, D2, F1, F2 and A1 hold")
                .endsWith("--max-overlap 10 mm: 1 overlap deeper: fail\n");

        CliRun within = CliRun.of("check", trace.toString(), "--max-overlap", "20");
        assertThat(within.exitCode()).isZero();
        assertThat(within.out()).endsWith("--max-overlap 20 mm: no overlap is deeper\n");
    }

    @Test
    void robotsThatStayApartPassAnyMaxOverlap() throws Exception {
        Path trace = write(pos(0, 0, 0), pos(0, 1, 400), pos(1, 1, 350), "{\"ev\":\"end\",\"t\":2,\"reason\":\"until\"}");
        CliRun check = CliRun.of("check", trace.toString(), "--max-overlap", "0");
        assertThat(check.exitCode()).isZero();
        assertThat(check.out()).contains("smallest gap between robots (from the recorded fixes, sensor noise included): "
                + "50.000 mm, robots 0 and 1 at 1.000 s\n")
                .contains("overlaps (gap < 0): none\n").endsWith("--max-overlap 0 mm: no overlap is deeper\n");
    }

    @Test
    void aViolationStillFailsWithStatusOneAndTheGapsAreStillReported() throws Exception {
        Path trace = write(pos(0, 0, 0), pos(0, 1, 400),
                "{\"ev\":\"reachavoid\",\"t\":1,\"robot\":0,\"target\":{\"x\":1000,\"y\":0,\"z\":0},\"unsafe\":[]}",
                "{\"ev\":\"flags\",\"t\":2,\"robot\":0,\"active\":false,\"done\":true,\"failed\":false}",
                "{\"ev\":\"end\",\"t\":3,\"reason\":\"until\"}");
        CliRun check = CliRun.of("check", trace.toString());
        assertThat(check.exitCode()).isEqualTo(1);
        assertThat(check.out()).startsWith("robot 0: D1 at 2.0 s").contains(": 1 violation\n")
                .contains("smallest gap between robots (from the recorded fixes, sensor noise included): 100.000 mm");
    }

    @Test
    void listsTheTwentyDeepestOverlapsAndCountsTheRest() throws Exception {
        // Robot 1 dips into robot 0 25 times, k + 1 mm deep the k-th time.
        List<String> lines = new ArrayList<>(List.of(pos(0, 0, 0)));
        for (int k = 0; k < 25; k++) {
            lines.add(pos(2 * k, 1, 400));
            lines.add(pos(2 * k + 1, 1, 300 - (k + 1)));
        }
        lines.add(pos(50, 1, 400));
        lines.add("{\"ev\":\"end\",\"t\":51,\"reason\":\"until\"}");
        CliRun check = CliRun.of("check", write(lines.toArray(new String[0])).toString(), "--max-overlap", "12.5");
        assertThat(check.exitCode()).isEqualTo(1);
        assertThat(check.out()).contains("overlaps (gap < 0): 25, deepest 25.000 mm; the 20 deepest:\n"
                + "  robots 0 and 1 from 49.000 s to 50.000 s, deepest 25.000 mm at 49.000 s\n")
                .contains("deepest 6.000 mm").doesNotContain("deepest 5.000 mm").contains("  and 5 more\n")
                .endsWith("--max-overlap 12.5 mm: 13 overlaps deeper: fail\n");
    }

    @Test
    void theJsonResultCarriesTheGapsAndOkFollowsTheExitStatus() throws Exception {
        CliRun check = CliRun.of("check", overlapping().toString(), "--json", "--max-overlap", "10");
        assertThat(check.exitCode()).isEqualTo(1);
        JsonNode result = new ObjectMapper().readTree(check.out());
        assertThat(result.get("ok").asBoolean()).isFalse();
        assertThat(result.get("violations")).isEmpty();
        assertThat(result.get("smallestGap").toString()).isEqualTo("{\"robots\":[0,1],\"gapMm\":-20,\"t\":3}");
        assertThat(result.get("overlaps").toString()).isEqualTo(
                "[{\"robots\":[0,1],\"startS\":2,\"endS\":4,\"open\":false,\"depthMm\":20,\"deepestS\":3}]");
        assertThat(result.get("maxOverlapMm").asDouble()).isEqualTo(10);
    }

    @Test
    void aHeaderWithAZeroDwellTimeIsExit65NamingTheField() throws Exception {
        Path file = dir.resolve("trace.jsonl");
        Files.writeString(file, HEADER.replaceFirst("\"dtS\":1", "\"dtS\":0") + "\n" + pos(0, 0, 0) + "\n");
        CliRun check = CliRun.of("check", file.toString());
        assertThat(check.exitCode()).isEqualTo(65);
        assertThat(check.err()).isEqualTo(file + ":1:126: robots[0].dtS: must be a positive number of seconds, at most "
                + "10,000,000, not 0\n");
        assertThat(check.out()).isEmpty();
    }

    @Test
    void aNegativeMaxOverlapIsAUsageError() throws Exception {
        CliRun check = CliRun.of("check", overlapping().toString(), "--max-overlap", "-1");
        assertThat(check.exitCode()).isEqualTo(64);
        assertThat(check.err()).contains("--max-overlap must be a number of millimetres >= 0");
    }

    @Test
    void aTraceWithoutItsEndLineIsBadInputNamingItsLastLineUnlessAllowed() throws Exception {
        Path cut = write(pos(0, 0, 0), pos(0, 1, 400), pos(1, 1, 350));
        CliRun check = CliRun.of("check", cut.toString());
        assertThat(check.exitCode()).isEqualTo(65);
        assertThat(check.err()).isEqualTo(cut + ":4: the trace stops here without its end line: the run did not finish "
                + "writing it (it was killed, or the disk filled), so what follows this line is missing; "
                + "--allow-incomplete checks what there is\n");
        assertThat(check.out()).isEmpty();

        CliRun allowed = CliRun.of("check", cut.toString(), "--allow-incomplete");
        assertThat(allowed.exitCode()).isZero();
        assertThat(allowed.err()).startsWith("starl check: warning: " + cut + ":4: the trace stops here");
        assertThat(allowed.out()).startsWith("two: 2 robots, 1.0 s (incomplete): D1, D2, F1, F2 and A1 hold\n");
        CliRun json = CliRun.of("check", cut.toString(), "--allow-incomplete", "--json");
        assertThat(new ObjectMapper().readTree(json.out()).get("complete").asBoolean()).isFalse();
    }

    @Test
    void aTraceCutMidLineIsRefusedAtThatLineInOurWords() throws Exception {
        Path cut = dir.resolve("cut.jsonl");
        Files.writeString(cut, HEADER + "\n" + pos(0, 0, 0) + "\n" + pos(1, 0, 10).substring(0, 30));
        CliRun check = CliRun.of("check", cut.toString());
        assertThat(check.exitCode()).isEqualTo(65);
        assertThat(check.err()).isEqualTo(cut + ":3:31: not a JSON object: the line ends before its JSON value does "
                + "(was it cut short?)\n");
    }

    @Test
    void aFileThatIsNoTraceIsRefusedWithoutTheJsonLibrarysWords() throws Exception {
        Path readme = Path.of("..", "README.md").toAbsolutePath().normalize();
        CliRun check = CliRun.of("check", readme.toString());
        assertThat(check.exitCode()).isEqualTo(65);
        assertThat(check.err()).isEqualTo(readme + ":1:1: not a JSON object: unexpected '#'\n");
        Path prose = Files.writeString(dir.resolve("notes.jsonl"), "StarL is a framework\n");
        assertThat(CliRun.of("check", prose.toString()).err()).isEqualTo(prose + ":1:1: not a JSON object: unexpected "
                + "word 'StarL' (text in JSON is in double quotes)\n");
        Path comment = Files.writeString(dir.resolve("comment.jsonl"), HEADER + "\n// a comment\n");
        assertThat(CliRun.of("check", comment.toString()).err()).isEqualTo(comment + ":2:1: not a JSON object: "
                + "unexpected '/'\n");
        Path twice = Files.writeString(dir.resolve("twice.jsonl"), HEADER + " " + pos(0, 0, 0) + "\n");
        assertThat(CliRun.of("check", twice.toString()).err()).startsWith(twice + ":1:").endsWith(": more after the "
                + "line's JSON object; a trace has one object per line\n");
        for (Path file : new Path[] {readme, prose, comment, twice}) {
            assertThat(CliRun.of("check", file.toString()).err()).doesNotContain("ALLOW_").doesNotContain("Feature")
                    .doesNotContain("code ").doesNotContain("Source:").doesNotContain("Exception");
        }
    }

    @Test
    void oneRobotIsOneRobot() throws Exception {
        Path file = dir.resolve("one.jsonl");
        Files.writeString(file, HEADER.replaceFirst(",\\{\"id\":1[^}]*}", "") + "\n" + pos(0, 0, 0) + "\n"
                + "{\"ev\":\"end\",\"t\":1,\"reason\":\"until\"}\n");
        CliRun check = CliRun.of("check", file.toString());
        assertThat(check.exitCode()).as(check.err()).isZero();
        assertThat(check.out()).startsWith("two: 1 robot, 1.0 s: D1, D2, F1, F2 and A1 hold\n");
    }

    /** Robot 0 is sent 1000 mm along and says done from where it stands: D1 fails by 949.999 mm. */
    private Path doneFarFromTheTarget(String reason) throws Exception {
        return write(pos(0, 0, 0), pos(0, 1, 400),
                "{\"ev\":\"reachavoid\",\"t\":1,\"robot\":0,\"target\":{\"x\":1000,\"y\":0,\"z\":0},\"unsafe\":[]}",
                "{\"ev\":\"flags\",\"t\":1,\"robot\":0,\"active\":true,\"done\":false,\"failed\":false}",
                "{\"ev\":\"flags\",\"t\":2,\"robot\":0,\"active\":false,\"done\":true,\"failed\":false}",
                "{\"ev\":\"var\",\"t\":0,\"robot\":0,\"name\":\"leg\",\"value\":0}",
                "{\"ev\":\"var\",\"t\":0,\"robot\":1,\"name\":\"leg\",\"value\":0}",
                "{\"ev\":\"var\",\"t\":2.5,\"robot\":0,\"name\":\"leg\",\"value\":1}",
                "{\"ev\":\"end\",\"t\":3,\"reason\":\"" + reason + "\"}");
    }

    @Test
    void robustnessPrintsATableOfTheValuesAfterTheReportAndKeepsTheExitStatus() throws Exception {
        CliRun check = CliRun.of("check", doneFarFromTheTarget("allDone").toString(), "--robustness");
        assertThat(check.exitCode()).as(check.err()).isEqualTo(1);
        assertThat(check.out()).startsWith("robot 0: D1 at 2.0 s").endsWith("""
                overlaps (gap < 0): none
                robustness (negative: the property fails; +inf: vacuous, nothing to measure it on):
                  name                value  unit  where             why
                  D1               -949.999  mm    robot 0, 2.000 s  robot 0 set done at 2.000 s; since the call at 1.000 s it came within 1000.000 mm of the target (q_d + 0.001 = 50.001 mm)
                  D2                   +inf  s     -                 vacuous: no robot stayed within q_d of its target with done unset at the end of the segment, nor cleared done
                  F1                   +inf  mm    -                 vacuous: no robot set failed
                  F2                   +inf  s     -                 vacuous: no robot stayed within q_d of its unsafe set with failed unset at the end of the segment
                  A1                  1.000        -                 active was never set together with or after done or failed since a call
                  unsafeClearance      +inf  mm    -                 vacuous: no call had an unsafe set
                  unsafeDwell          +inf  s     -                 vacuous: no call had an unsafe set
                  smallestGap       100.000  mm    robot 0, 0.000 s  robots 0 and 1 came within 100.000 mm of each other's bodies at 0.000 s
                """);
        CliRun holds = CliRun.of("check", overlapping().toString(), "--robustness");
        assertThat(holds.exitCode()).isZero();
        assertThat(holds.out()).contains("  smallestGap      -20.000  mm    robot 0, 3.000 s  the bodies of robots 0 and 1 "
                + "overlapped by 20.000 mm at 3.000 s\n");
    }

    @Test
    void aDeadlineAndWantedVariablesAddTheirValuesAndImplyRobustness() throws Exception {
        Path trace = doneFarFromTheTarget("allDone");
        CliRun check = CliRun.of("check", trace.toString(), "--deadline", "5", "--want", "leg=1");
        assertThat(check.exitCode()).as(check.err()).isEqualTo(1);
        assertThat(check.out()).contains("\n  goalSlack           2.000  s     3.000 s           every robot was done at "
                + "3.000 s, deadline 5.0 s\n")
                .endsWith("\n  variable:leg       -1.000        robot 1, 0.000 s  robot 1 ends with leg = 0 (from 0.000 s), "
                        + "wanted 1.0\n");
        CliRun late = CliRun.of("check", doneFarFromTheTarget("until").toString(), "--deadline", "5");
        assertThat(late.out()).contains("  goalSlack          -0.001  s     3.000 s           the run never stopped all done: the "
                + "run ended by 'until' at 3.000 s, deadline 5.0 s");
    }

    @Test
    void theJsonResultCarriesTheRobustnessValuesWithInfinityAsText() throws Exception {
        CliRun check = CliRun.of("check", doneFarFromTheTarget("allDone").toString(), "--json", "--robustness",
                "--want", "leg=true", "--deadline", "2");
        assertThat(check.exitCode()).as(check.err()).isEqualTo(1);
        JsonNode result = new ObjectMapper().readTree(check.out());
        assertThat(result.get("ok").asBoolean()).isFalse();
        JsonNode values = result.get("robustness");
        List<String> names = new ArrayList<>();
        values.forEach(v -> names.add(v.get("name").asText()));
        assertThat(names).containsExactly("D1", "D2", "F1", "F2", "A1", "unsafeClearance", "unsafeDwell", "smallestGap",
                "goalSlack", "variable:leg");
        assertThat(values.get(0).toString()).isEqualTo("{\"name\":\"D1\",\"value\":-949.999,\"unit\":\"mm\","
                + "\"robot\":0,\"t\":2,\"why\":\"robot 0 set done at 2.000 s; since the call at 1.000 s it came within "
                + "1000.000 mm of the target (q_d + 0.001 = 50.001 mm)\"}");
        assertThat(values.get(1).get("value").asText()).isEqualTo("+inf");
        assertThat(values.get(1).get("robot").isNull()).isTrue();
        assertThat(values.get(1).get("t").isNull()).isTrue();
        assertThat(values.get(8).get("value").asDouble()).isEqualTo(-1);
        assertThat(values.get(9).get("value").asDouble()).isEqualTo(-1);
        // Without --robustness the object is what it was.
        JsonNode plain = new ObjectMapper().readTree(CliRun.of("check", overlapping().toString(), "--json").out());
        assertThat(plain.has("robustness")).isFalse();
    }

    @Test
    void aBadWantIsAUsageErrorNamingTheOption() throws Exception {
        Path trace = doneFarFromTheTarget("allDone");
        for (String bad : new String[] {"leg", "leg=", "=1", "leg=far", "leg=NaN", "leg=1e999"}) {
            CliRun check = CliRun.of("check", trace.toString(), "--want", bad);
            assertThat(check.exitCode()).as(bad).isEqualTo(64);
            assertThat(check.err()).as(bad).isEqualTo("starl check: --want " + bad + ": must be NAME=VALUE, a recorded "
                    + "variable and a number, e.g. --want leg=4\n");
            assertThat(check.out()).isEmpty();
        }
        CliRun twice = CliRun.of("check", trace.toString(), "--want", "leg=1", "--want", "leg=2");
        assertThat(twice.exitCode()).isEqualTo(64);
        assertThat(twice.err()).isEqualTo("starl check: --want leg=2: leg is wanted twice\n");
        CliRun unknown = CliRun.of("check", trace.toString(), "--want", "lgs=1");
        assertThat(unknown.exitCode()).isEqualTo(64);
        assertThat(unknown.err()).isEqualTo("starl check: --want: the trace records no variable 'lgs': it records leg\n");
        assertThat(unknown.out()).isEmpty();
        CliRun deadline = CliRun.of("check", trace.toString(), "--deadline", "-1");
        assertThat(deadline.exitCode()).isEqualTo(64);
        assertThat(deadline.err()).isEqualTo("starl check: --deadline must be a number of seconds >= 0, not -1.0\n");
    }
}
