package org.starl.cli;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.networknt.schema.Error;
import com.networknt.schema.Schema;
import com.networknt.schema.SchemaRegistry;
import com.networknt.schema.SpecificationVersion;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import java.util.stream.Stream;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The trace format's schema (docs/reference/trace.schema.json) against real traces: every line
 * of a run of every example, and of runs made to have the rarer events (a give-up, a run-time
 * stop, faults, contacts), validates; and between them they use every event the schema
 * defines, so no definition goes untested.
 */
class TraceSchemaTest {
    private static final Path ROOT = Path.of("..").toAbsolutePath().normalize();
    private static final Path SCHEMA_SCENARIOS = Path.of("src/test/resources/schema").toAbsolutePath();
    private static final ObjectMapper JSON = new ObjectMapper();
    private static JsonNode schemaDocument;
    private static Schema schema;

    @TempDir
    Path dir;

    @BeforeAll
    static void loadSchema() throws IOException {
        schemaDocument = JSON.readTree(ROOT.resolve("docs/reference/trace.schema.json").toFile());
        schema = SchemaRegistry.withDefaultDialect(SpecificationVersion.DRAFT_2020_12).getSchema(schemaDocument);
    }

    @Test
    void everyLineOfRealTracesValidatesAndEveryDefinedEventOccurs() throws Exception {
        List<Path> scenarios = new ArrayList<>();
        try (Stream<Path> examples = Files.list(ROOT.resolve("examples"))) {
            examples.filter(p -> p.toString().endsWith(".json")).sorted().forEach(scenarios::add);
        }
        scenarios.add(SCHEMA_SCENARIOS.resolve("bad-day.json"));
        scenarios.add(SCHEMA_SCENARIOS.resolve("blind-swap.json"));
        Set<String> seen = new TreeSet<>();
        for (Path scenario : scenarios) {
            Path trace = dir.resolve(scenario.getFileName() + ".jsonl");
            CliRun sim = CliRun.of("sim", scenario.toString(), "--until", "15", "--trace", trace.toString());
            assertThat(sim.exitCode()).as(scenario + ": " + sim.err()).isZero();
            long number = 0;
            for (String text : Files.readAllLines(trace)) {
                number++;
                JsonNode line = JSON.readTree(text);
                List<Error> errors = schema.validate(line);
                assertThat(errors).as("%s line %d: %s", trace.getFileName(), number, text).isEmpty();
                seen.add(line.get("ev").asText());
            }
        }
        Set<String> defined = new TreeSet<>();
        schemaDocument.get("allOf").forEach(rule -> defined.add(rule.at("/if/properties/ev/const").asText()));
        assertThat(seen).as("events the runs wrote").containsAll(defined);
    }

    @Test
    void theSchemaRefusesWhatTheReadersRefuse() throws Exception {
        String robot = "{\"id\":0,\"platform\":\"irobot-create\",\"qdMm\":50,\"dtS\":%s,\"radiusMm\":165,\"dims\":%s}";
        String header = "{\"ev\":\"meta\",\"format\":\"starl-trace/1\",\"scenario\":\"s\",\"seed\":1,\"robots\":[%s]}";
        assertThat(schema.validate(JSON.readTree(String.format(header, String.format(robot, "1", "2"))))).isEmpty();
        assertThat(schema.validate(JSON.readTree(String.format(header, String.format(robot, "0", "2"))))).isNotEmpty();
        assertThat(schema.validate(JSON.readTree(String.format(header, String.format(robot, "1", "7"))))).isNotEmpty();
        assertThat(schema.validate(JSON.readTree("{\"ev\":\"pos\",\"t\":1,\"robot\":0,\"x\":1,\"y\":2,\"z\":0}")))
                .as("a position without its yaw").isNotEmpty();
        assertThat(schema.validate(JSON.readTree("{\"ev\":\"contact\",\"t\":1,\"robot\":0,\"with\":\"a tree\"}")))
                .isNotEmpty();
        assertThat(schema.validate(JSON.readTree("{\"ev\":\"tomorrow\",\"t\":1,\"anything\":[1]}")))
                .as("an event of a newer writer").isEmpty();
    }
}
