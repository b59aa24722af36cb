package org.starl.cli;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.MappingIterator;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.dataformat.csv.CsvMapper;
import com.fasterxml.jackson.dataformat.csv.CsvSchema;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code starl export}: a real run's trace as CSV tables that read back to the trace's own values. */
class ExportCommandTest {
    private static final Path EXAMPLES = Path.of("..", "examples").toAbsolutePath().normalize();
    private static final ObjectMapper JSON = new ObjectMapper();

    @TempDir
    Path dir;

    @Test
    void everyEventOfARealRunIsARowWithTheTracesValues() throws Exception {
        Path trace = dir.resolve("swap.jsonl");
        CliRun sim = CliRun.of("sim", EXAMPLES.resolve("swap-creates.json").toString(), "--until", "40",
                "--trace", trace.toString());
        assertThat(sim.exitCode()).as(sim.err()).isZero();
        Path tables = dir.resolve("tables");

        CliRun export = CliRun.of("export", trace.toString(), "-o", tables.toString());

        assertThat(export.exitCode()).as(export.err()).isZero();
        List<JsonNode> lines = new ArrayList<>();
        for (String line : Files.readAllLines(trace)) {
            lines.add(JSON.readTree(line));
        }
        List<JsonNode> positions = events(lines, "pos");
        List<Map<String, String>> rows = read(tables.resolve("positions.csv"));
        assertThat(rows).hasSize(positions.size());
        for (int i = 0; i < rows.size(); i += 97) {
            JsonNode pos = positions.get(i);
            assertThat(Double.parseDouble(rows.get(i).get("t"))).isEqualTo(pos.get("t").asDouble());
            assertThat(Integer.parseInt(rows.get(i).get("robot"))).isEqualTo(pos.get("robot").asInt());
            assertThat(Double.parseDouble(rows.get(i).get("x"))).isEqualTo(pos.get("x").asDouble());
            assertThat(Double.parseDouble(rows.get(i).get("yaw"))).isEqualTo(pos.get("yaw").asDouble());
        }
        assertThat(read(tables.resolve("robots.csv"))).hasSize(lines.get(0).get("robots").size())
                .allSatisfy(robot -> assertThat(robot.get("platform")).isEqualTo("irobot-create"));
        List<Map<String, String>> calls = read(tables.resolve("calls.csv"));
        JsonNode firstCall = events(lines, "reachavoid").get(0);
        assertThat(calls).hasSize(events(lines, "reachavoid").size());
        assertThat(Double.parseDouble(calls.get(0).get("target_x"))).isEqualTo(firstCall.at("/target/x").asDouble());
        assertThat(calls.get(0).get("unsafe")).isEqualTo("[]");
        assertThat(read(tables.resolve("logs.csv"))).hasSize(events(lines, "log").size())
                .allSatisfy(log -> assertThat(log.get("text")).startsWith("arrived at"));
        assertThat(read(tables.resolve("flags.csv"))).hasSize(events(lines, "flags").size());
        assertThat(read(tables.resolve("run.csv"))).singleElement().satisfies(run -> {
            assertThat(run.get("scenario")).isEqualTo("swap-creates");
            assertThat(run.get("reason")).isEqualTo("allDone");
        });
        assertThat(export.out()).contains(String.format("positions.csv (%,d rows)", positions.size()));
    }

    @Test
    void textWithCommasQuotesAndLineBreaksReadsBackAsWritten() throws Exception {
        Path trace = dir.resolve("t.jsonl");
        String text = "a, \"quoted\" line\nand the next";
        Files.writeString(trace, String.join("\n",
                "{\"ev\":\"meta\",\"format\":\"starl-trace/1\",\"scenario\":\"s\",\"seed\":3,\"robots\":"
                        + "[{\"id\":0,\"platform\":\"irobot-create\",\"qdMm\":50,\"dtS\":1,\"radiusMm\":165,\"dims\":2}]}",
                "{\"ev\":\"log\",\"t\":1.5,\"robot\":0,\"text\":" + JSON.writeValueAsString(text) + "}",
                "{\"ev\":\"shared\",\"t\":2,\"robot\":0,\"name\":\"xs\",\"owner\":-1,\"value\":[1,2]}",
                "{\"ev\":\"someday\",\"t\":2,\"robot\":0}",
                "{\"ev\":\"end\",\"t\":3,\"reason\":\"until\"}", ""));

        CliRun export = CliRun.of("export", trace.toString(), "-o", dir.resolve("out").toString());

        assertThat(export.exitCode()).as(export.err()).isZero();
        assertThat(read(dir.resolve("out/logs.csv"))).singleElement()
                .satisfies(row -> assertThat(row.get("text")).isEqualTo(text));
        assertThat(read(dir.resolve("out/shared.csv"))).singleElement()
                .satisfies(row -> assertThat(row.get("value")).isEqualTo("[1,2]"));
        assertThat(read(dir.resolve("out/contacts.csv"))).isEmpty();
        assertThat(Files.readString(dir.resolve("out/contacts.csv"))).startsWith("t,robot,with");
    }

    @Test
    void aTraceThatCannotBeReadIsRefusedWithItsLine() throws Exception {
        String header = "{\"ev\":\"meta\",\"format\":\"starl-trace/1\",\"scenario\":\"s\",\"seed\":1,\"robots\":"
                + "[{\"id\":0,\"platform\":\"irobot-create\",\"qdMm\":50,\"dtS\":1,\"radiusMm\":165,\"dims\":2}]}\n";
        Path bad = dir.resolve("bad.jsonl");
        Files.writeString(bad, header + "{\"ev\":\"pos\",\n");
        CliRun broken = CliRun.of("export", bad.toString(), "-o", dir.resolve("x").toString());
        assertThat(broken.exitCode()).isEqualTo(65);
        assertThat(broken.err()).contains("bad.jsonl:2:").contains("the line ends before its JSON value does")
                .doesNotContain("Exception");
        assertThat(dir.resolve("x")).as("the tables written before the bad line are kept").exists();

        Path badHeader = dir.resolve("bad-header.jsonl");
        Files.writeString(badHeader, header.replace("\"dtS\":1", "\"dtS\":0"));
        CliRun zeroDwell = CliRun.of("export", badHeader.toString(), "-o", dir.resolve("w").toString());
        assertThat(zeroDwell.exitCode()).as("the header is held to the same rules as check's").isEqualTo(65);
        assertThat(zeroDwell.err()).contains("bad-header.jsonl:1:").contains("dtS");

        Path empty = dir.resolve("empty.jsonl");
        Files.writeString(empty, "");
        CliRun nothing = CliRun.of("export", empty.toString(), "-o", dir.resolve("y").toString());
        assertThat(nothing.exitCode()).isEqualTo(65);
        assertThat(nothing.err()).contains("empty.jsonl: the trace is empty");

        CliRun missing = CliRun.of("export", dir.resolve("none.jsonl").toString(), "-o", dir.resolve("z").toString());
        assertThat(missing.exitCode()).isEqualTo(66);
        assertThat(missing.err()).isEqualTo("starl export: " + dir.resolve("none.jsonl") + ": no such file\n");

        Path file = dir.resolve("a-file");
        Files.writeString(file, "");
        Files.writeString(bad, header);
        CliRun unwritable = CliRun.of("export", bad.toString(), "-o", file.resolve("sub").toString());
        assertThat(unwritable.exitCode()).isEqualTo(73);
        assertThat(unwritable.err()).startsWith("starl export: cannot create " + file.resolve("sub") + ": ");
    }

    private static List<JsonNode> events(List<JsonNode> lines, String event) {
        List<JsonNode> found = new ArrayList<>();
        for (JsonNode line : lines) {
            if (line.path("ev").asText().equals(event)) {
                found.add(line);
            }
        }
        return found;
    }

    private static List<Map<String, String>> read(Path csv) throws IOException {
        CsvMapper mapper = new CsvMapper();
        try (MappingIterator<Map<String, String>> rows = mapper.readerForMapOf(String.class)
                .with(CsvSchema.emptySchema().withHeader()).readValues(csv.toFile())) {
            return rows.readAll();
        }
    }
}
