package org.starl.cli;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.MappingIterator;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.dataformat.csv.CsvMapper;
import com.fasterxml.jackson.dataformat.csv.CsvSchema;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Variables over time on a real run of the wall tour: sim --record writes var events, export's
 * variables.csv reads back to them, plot --var draws them; names that are not variables are
 * refused with the program's variables.
 */
class RecordedVariablesTest {
    private static final Path EXAMPLES = Path.of("..", "examples").toAbsolutePath().normalize();
    private static final ObjectMapper JSON = new ObjectMapper();

    @TempDir
    static Path dir;
    static Path trace;
    static List<JsonNode> vars = new ArrayList<>();

    @BeforeAll
    static void runTheTourRecordingItsState() throws Exception {
        trace = dir.resolve("tour.jsonl");
        CliRun sim = CliRun.of("sim", EXAMPLES.resolve("wall-tour.json").toString(), "--trace", trace.toString(),
                "--record", "loc,leg");
        assertThat(sim.exitCode()).as(sim.err()).isZero();
        for (String line : Files.readAllLines(trace)) {
            JsonNode node = JSON.readTree(line);
            if (node.get("ev").asText().equals("var")) {
                vars.add(node);
            }
        }
    }

    @Test
    void theTraceHasTheLegAndTheStateAsTheyChanged() {
        assertThat(vars.get(0).toString()).isEqualTo("{\"ev\":\"var\",\"t\":0,\"robot\":0,\"name\":\"loc\",\"value\":\"init\"}");
        assertThat(vars.get(1).toString()).isEqualTo("{\"ev\":\"var\",\"t\":0,\"robot\":0,\"name\":\"leg\",\"value\":0}");
        // The tour has four way-points: leg counts 1, 2, 3, 4 as each is reached, and loc ends finished.
        assertThat(vars).filteredOn(v -> v.get("name").asText().equals("leg")).extracting(v -> v.get("value").asInt())
                .containsExactly(0, 1, 2, 3, 4);
        JsonNode lastLoc = vars.stream().filter(v -> v.get("name").asText().equals("loc")).reduce((a, b) -> b).orElseThrow();
        assertThat(lastLoc.get("value").asText()).isEqualTo("finished");
        assertThat(TraceSchema.errors(vars.get(0))).isEmpty();
    }

    @Test
    void exportsVariablesCsvWithARowPerVarEventAndItsValues() throws Exception {
        Path tables = dir.resolve("tables");
        CliRun export = CliRun.of("export", trace.toString(), "-o", tables.toString());
        assertThat(export.exitCode()).as(export.err()).isZero();
        assertThat(export.out()).contains("variables.csv (" + vars.size() + " rows)");
        List<Map<String, String>> rows;
        try (MappingIterator<Map<String, String>> read = new CsvMapper().readerForMapOf(String.class)
                .with(CsvSchema.emptySchema().withHeader()).readValues(tables.resolve("variables.csv").toFile())) {
            rows = read.readAll();
        }
        assertThat(rows).hasSameSizeAs(vars);
        for (int i = 0; i < rows.size(); i++) {
            JsonNode v = vars.get(i);
            assertThat(Double.parseDouble(rows.get(i).get("t"))).isEqualTo(v.get("t").asDouble());
            assertThat(rows.get(i).get("robot")).isEqualTo(v.get("robot").asText());
            assertThat(rows.get(i).get("name")).isEqualTo(v.get("name").asText());
            assertThat(rows.get(i).get("value")).isEqualTo(v.get("value").asText());
        }
        assertThat(Files.readString(tables.resolve("variables.csv"))).startsWith("t,robot,name,value\n");
    }

    @Test
    void plotVarDrawsEachRecordedVariableAgainstTime() throws Exception {
        Path plots = dir.resolve("plots");
        CliRun plot = CliRun.of("plot", trace.toString(), "-o", plots.toString(), "--var", "loc,leg");
        assertThat(plot.exitCode()).as(plot.err()).isZero();
        assertThat(plot.out()).contains("var-loc.png").contains("var-leg.png");
        BufferedImage loc = ImageIO.read(plots.resolve("var-loc.png").toFile());
        assertThat(loc.getWidth()).isEqualTo(1000);
    }

    @Test
    void plotVarOfAVariableTheTraceDoesNotRecordIsAUsageErrorNamingWhatItRecords() {
        CliRun plot = CliRun.of("plot", trace.toString(), "-o", dir.resolve("x").toString(), "--var", "route");
        assertThat(plot.exitCode()).isEqualTo(64);
        assertThat(plot.err()).isEqualTo("starl plot: --var route: " + trace + " records no variable route; it records "
                + "loc, leg\n");
        assertThat(dir.resolve("x")).doesNotExist();
    }

    @Test
    void recordOfANameThatIsNoVariableIsRefusedWithTheProgramsVariables() throws Exception {
        CliRun sim = CliRun.of("sim", EXAMPLES.resolve("wall-tour.json").toString(), "--record", "loc,lgs");
        assertThat(sim.exitCode()).isEqualTo(64);
        assertThat(sim.err()).endsWith("starl sim: --record loc,lgs: 'lgs' is not a variable of the program; tour.starl "
                + "has loc, route, leg\n");

        Path scenario = Files.writeString(dir.resolve("tour.json"), Files.readString(EXAMPLES.resolve("wall-tour.json"))
                .replace("\"../apps/", "\"" + EXAMPLES.resolve("../apps").normalize() + "/")
                .replace("\"seed\": 42,", "\"seed\": 42, \"record\": [\"lap\"],"));
        CliRun recorded = CliRun.of("sim", scenario.toString());
        assertThat(recorded.exitCode()).isEqualTo(65);
        assertThat(recorded.err()).endsWith(scenario + ": record: 'lap' is not a variable of the program; tour.starl "
                + "has loc, route, leg\n");
    }

    @Test
    void aListCannotBeDrawnButIsExported() throws Exception {
        Path lists = dir.resolve("route.jsonl");
        CliRun sim = CliRun.of("sim", EXAMPLES.resolve("wall-tour.json").toString(), "--until", "1", "--trace",
                lists.toString(), "--record", "route");
        assertThat(sim.exitCode()).as(sim.err()).isZero();
        CliRun plot = CliRun.of("plot", lists.toString(), "-o", dir.resolve("y").toString(), "--var", "route");
        assertThat(plot.exitCode()).isEqualTo(64);
        assertThat(plot.err()).isEqualTo("starl plot: --var route: route holds lists, which have no axis to be drawn on "
                + "against time; starl export writes its values to variables.csv\n");
        CliRun export = CliRun.of("export", lists.toString(), "-o", dir.resolve("route-tables").toString());
        assertThat(export.exitCode()).isZero();
        assertThat(Files.readString(dir.resolve("route-tables/variables.csv")))
                .contains("\"[{\"\"x\"\":1000,\"\"y\"\":1000,\"\"z\"\":0},");
    }
}
