package org.starl.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.nio.file.Files;
import java.nio.file.Path;
import java.sql.Connection;
import java.sql.DriverManager;
import java.sql.ResultSet;
import java.sql.Statement;
import java.time.Duration;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Properties;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.starl.sweep.RunSpec;
import org.starl.sweep.Sweep;
import org.starl.sweep.SweepLoader;

/**
 * {@code starl sweep} against the commands a user would run one by one: each row is what
 * {@code starl sim} and {@code starl check} say of the same scenario and seed, whose trace has
 * the same bytes as the one the sweep kept.
 */
class SweepCommandTest {
    private static final Path REPOSITORY = Path.of("..").toAbsolutePath().normalize();
    private static final ObjectMapper JSON = new ObjectMapper();

    @TempDir
    Path dir;

    private Path examples;

    @BeforeEach
    void copyTheTours() throws Exception {
        Path app = dir.resolve("apps/reach-avoid-tour/tour.starl");
        Files.createDirectories(app.getParent());
        Files.copy(REPOSITORY.resolve("apps/reach-avoid-tour/tour.starl"), app);
        examples = Files.createDirectories(dir.resolve("examples"));
        for (String name : List.of("wall-tour.json", "wall-tour-drone.json")) {
            Files.writeString(examples.resolve(name), Files.readString(REPOSITORY.resolve("examples").resolve(name))
                    .replace("\"until\": 120.0", "\"until\": 45"));
        }
    }

    @Test
    void eachRowIsWhatSimAndCheckSayOfTheSameRunWhoseTraceHasTheSameBytes() throws Exception {
        Path sweepFile = Files.writeString(examples.resolve("tours.sweep.json"), """
                {"name": "tours", "scenarios": ["wall-tour.json", "wall-tour-drone.json"], "seeds": {"from": 1, "to": 2},
                 "axes": [{"network.loss": [0, 0.2]}],
                 "goal": {"ended": "allDone", "variables": {"leg": 4}, "noViolations": ["D1", "D2", "F1", "F2", "A1"]}}
                """);
        Path out = dir.resolve("out");
        CliRun sweep = CliRun.of("sweep", sweepFile.toString(), "-o", out.toString(), "--jobs", "2", "--keep-traces", "all");
        assertThat(sweep.exitCode()).as(sweep.err()).isZero();
        assertThat(sweep.out()).contains("sweep tours: 8 runs, 8 ran now").contains("on 2 jobs");
        assertThat(sweep.err()).contains("8/8");
        List<Map<String, Object>> rows = rows(out);
        assertThat(rows).hasSize(8);
        Sweep expanded = new SweepLoader().load(sweepFile);
        for (Map<String, Object> row : rows) {
            RunSpec spec = expanded.runs().get((Integer) row.get("run"));
            // The run alone: its scenario beside the original, so that the program's path resolves the same.
            Path scenario = Files.writeString(examples.resolve("run-" + spec.run() + ".json"), spec.scenarioJson());
            Path trace = dir.resolve("alone-" + spec.run() + ".jsonl");
            CliRun sim = CliRun.of("sim", scenario.toString(), "--seed", Long.toString(spec.seed()), "--trace",
                    trace.toString(), "--json");
            assertThat(sim.exitCode()).as(sim.err()).isZero();
            assertThat(Files.readAllBytes(out.resolve((String) row.get("trace")))).isEqualTo(Files.readAllBytes(trace));
            JsonNode simSays = JSON.readTree(sim.out());
            assertThat(row.get("ended")).isEqualTo(simSays.get("reason").asText());
            assertThat((Double) row.get("end_s")).isEqualTo(simSays.get("endS").asDouble());
            assertThat(row.get("all_done_s")).isEqualTo(simSays.get("reason").asText().equals("allDone")
                    ? simSays.get("endS").asDouble() : null);
            assertThat(row.get("messages_sent")).isEqualTo(simSays.get("radio").get("sent").asLong());
            CliRun check = CliRun.of("check", trace.toString(), "--json");
            JsonNode checkSays = JSON.readTree(check.out());
            assertThat(row.get("violations")).isEqualTo(checkSays.get("violations").size());
            JsonNode gap = checkSays.get("smallestGap");
            assertThat(row.get("smallest_gap_mm")).isEqualTo(gap.isNull() ? null : gap.get("gapMm").asDouble());
            assertThat(row.get("seed")).isEqualTo(spec.seed());
            assertThat(row.get("scenario")).isEqualTo(simSays.get("scenario").asText());
        }
        assertThat(rows).extracting(row -> row.get("team")).containsOnly("irobot-create x1", "ardrone2 x1");
    }

    @Test
    void aSweepKilledMidwayResumesToTheRowsOfAnUninterruptedOne() throws Exception {
        Path sweepFile = Files.writeString(examples.resolve("many.sweep.json"), """
                {"name": "many", "scenarios": ["wall-tour.json"], "seeds": {"from": 1, "to": 60},
                 "goal": {"ended": "allDone", "variables": {"leg": 4}}}
                """);
        Path killed = dir.resolve("killed");
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        Process sweep = new ProcessBuilder(java, "-cp", System.getProperty("java.class.path"),
                StarlCommand.class.getName(), "sweep", sweepFile.toString(), "-o", killed.toString(), "--jobs", "2",
                "--keep-traces", "all").redirectErrorStream(true).redirectOutput(dir.resolve("killed.log").toFile()).start();
        // Killed without warning (no shutdown hook runs) once a few runs are in the table: each kept
        // trace is moved into place after its run ends, just before its row is committed.
        await("six runs in the table").atMost(Duration.ofSeconds(120)).pollInterval(Duration.ofMillis(20))
                .until(() -> keptTraces(killed) >= 6 || !sweep.isAlive());
        sweep.destroyForcibly().waitFor();
        assertThat(keptTraces(killed)).as(Files.readString(dir.resolve("killed.log"))).isBetween(6, 59);

        CliRun resumed = CliRun.of("sweep", sweepFile.toString(), "-o", killed.toString(), "--keep-traces", "all");
        assertThat(resumed.exitCode()).as(resumed.err()).isZero();
        assertThat(resumed.out()).contains("done before)");
        Path whole = dir.resolve("whole");
        assertThat(CliRun.of("sweep", sweepFile.toString(), "-o", whole.toString(), "--keep-traces", "all").exitCode())
                .isZero();
        List<Map<String, Object>> rows = rows(killed);
        rows.forEach(row -> row.remove("wall_s"));
        List<Map<String, Object>> wholeRows = rows(whole);
        wholeRows.forEach(row -> row.remove("wall_s"));
        assertThat(rows).hasSize(60).isEqualTo(wholeRows);
        for (Map<String, Object> row : rows) {
            String trace = (String) row.get("trace");
            assertThat(Files.readAllBytes(killed.resolve(trace))).isEqualTo(Files.readAllBytes(whole.resolve(trace)));
        }
    }

    private static int keptTraces(Path out) throws java.io.IOException {
        Path traces = out.resolve("traces");
        if (!Files.isDirectory(traces)) {
            return 0;
        }
        try (java.util.stream.Stream<Path> files = Files.list(traces)) {
            return (int) files.filter(file -> file.toString().endsWith(".jsonl")).count();
        }
    }

    @Test
    void aBadSweepFileIsExit65WithItsLineAndNothingIsWritten() throws Exception {
        Path sweepFile = Files.writeString(examples.resolve("bad.json"), """
                {"name": "bad", "scenarios": ["wall-tour.json"], "seeds": {"from": 1, "to": 2},
                 "axes": [{"network.loss": [0, 7]}], "goal": {"ended": "allDone"}}
                """);
        Path out = dir.resolve("out");
        CliRun run = CliRun.of("sweep", sweepFile.toString(), "-o", out.toString());
        assertThat(run.exitCode()).isEqualTo(StarlCommand.EXIT_BAD_INPUT);
        assertThat(run.err()).contains(sweepFile + ":2:").contains("axes[0].network.loss[1]: in wall-tour.json, 7 is refused")
                .doesNotContain("Exception").doesNotContain("\tat ");
        assertThat(out).doesNotExist();
        assertThat(CliRun.of("sweep", sweepFile.toString()).exitCode()).isEqualTo(StarlCommand.EXIT_USAGE);
        assertThat(CliRun.of("sweep", dir.resolve("none.json").toString(), "-o", out.toString()).exitCode())
                .isEqualTo(StarlCommand.EXIT_NO_INPUT);
        assertThat(CliRun.of("sweep", sweepFile.toString(), "-o", out.toString(), "--jobs", "0").exitCode())
                .isEqualTo(StarlCommand.EXIT_USAGE);
    }

    private static List<Map<String, Object>> rows(Path out) throws Exception {
        Properties readOnly = new Properties();
        readOnly.setProperty("duckdb.read_only", "true");
        List<Map<String, Object>> rows = new ArrayList<>();
        try (Connection connection = DriverManager.getConnection("jdbc:duckdb:" + out.resolve("results.duckdb"), readOnly);
             Statement statement = connection.createStatement();
             ResultSet result = statement.executeQuery("SELECT * FROM runs ORDER BY run")) {
            while (result.next()) {
                Map<String, Object> row = new LinkedHashMap<>();
                for (int c = 1; c <= result.getMetaData().getColumnCount(); c++) {
                    row.put(result.getMetaData().getColumnName(c), result.getObject(c));
                }
                rows.add(row);
            }
        }
        return rows;
    }
}
