package org.starl.cli;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The trace format's schema (docs/reference/trace.schema.json) against real traces: every line
 * of a run of every example, and of runs made to have the rarer events (recorded variables, a
 * give-up, a run-time stop, faults, contacts), validates; and between them they use every event the schema
 * defines but those of real robots only ({@code rejected}, held to the schema by
 * HostileInputRunTest), so no definition goes untested.
 */
class TraceSchemaTest {
    private static final Path ROOT = Path.of("..").toAbsolutePath().normalize();
    private static final Path SCHEMA_SCENARIOS = Path.of("src/test/resources/schema").toAbsolutePath();
    private static final Set<String> REAL_ROBOTS_ONLY = Set.of("rejected");
    private static final ObjectMapper JSON = new ObjectMapper();

    @TempDir
    Path dir;

    @Test
    void everyLineOfRealTracesValidatesAndEveryDefinedEventOccurs() throws Exception {
        List<Path> scenarios = new ArrayList<>();
        try (Stream<Path> examples = Files.list(ROOT.resolve("examples"))) {
            examples.filter(p -> p.toString().endsWith(".json")).sorted().forEach(scenarios::add);
        }
        scenarios.add(SCHEMA_SCENARIOS.resolve("bad-day.json"));
        scenarios.add(SCHEMA_SCENARIOS.resolve("blind-swap.json"));
        Set<String> seen = new TreeSet<>(REAL_ROBOTS_ONLY);
        for (Path scenario : scenarios) {
            Path trace = dir.resolve(scenario.getFileName() + ".jsonl");
            CliRun sim = CliRun.of("sim", scenario.toString(), "--until", "15", "--trace", trace.toString());
            assertThat(sim.exitCode()).as(scenario + ": " + sim.err()).isZero();
            assertThat(TraceSchema.invalidLines(trace)).isEmpty();
            for (String text : Files.readAllLines(trace)) {
                seen.add(JSON.readTree(text).get("ev").asText());
            }
        }
        assertThat(seen).as("events the runs wrote").containsAll(TraceSchema.definedEvents());
    }

    @Test
    void theSchemaRefusesWhatTheReadersRefuse() throws Exception {
        String robot = "{\"id\":0,\"platform\":\"irobot-create\",\"qdMm\":50,\"dtS\":%s,\"radiusMm\":165,\"dims\":%s}";
        String header = "{\"ev\":\"meta\",\"format\":\"starl-trace/1\",\"scenario\":\"s\",\"seed\":1,\"robots\":[%s]}";
        assertThat(errors(String.format(header, String.format(robot, "1", "2")))).isEmpty();
        assertThat(errors(String.format(header, String.format(robot, "0", "2")))).isNotEmpty();
        assertThat(errors(String.format(header, String.format(robot, "1", "7")))).isNotEmpty();
        assertThat(errors("{\"ev\":\"pos\",\"t\":1,\"robot\":0,\"x\":1,\"y\":2,\"z\":0}"))
                .as("a position without its yaw").isNotEmpty();
        assertThat(errors("{\"ev\":\"contact\",\"t\":1,\"robot\":0,\"with\":\"a tree\"}")).isNotEmpty();
        assertThat(errors("{\"ev\":\"tomorrow\",\"t\":1,\"anything\":[1]}")).as("an event of a newer writer")
                .isEmpty();
    }

    private static List<String> errors(String line) throws Exception {
        return TraceSchema.errors(JSON.readTree(line));
    }
}
