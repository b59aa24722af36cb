package org.starl.sim.export;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SequenceWriter;
import com.fasterxml.jackson.databind.node.ObjectNode;
import com.fasterxml.jackson.dataformat.csv.CsvMapper;
import com.fasterxml.jackson.dataformat.csv.CsvSchema;
import java.io.Closeable;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.starl.sim.trace.TraceCompleteness;
import org.starl.sim.trace.TraceFormatException;
import org.starl.sim.trace.TraceHeader;
import org.starl.sim.trace.TraceLines;

/**
 * Writes a trace as CSV tables ({@link TraceTables}) for pandas, R or a spreadsheet, in one pass
 * over its lines, so a trace of any length is exported in memory independent of its length.
 * Events of kinds it does not know are skipped, as the trace format asks of readers.
 */
public final class TraceExport {
    private final ObjectMapper json = new ObjectMapper();
    private final CsvMapper csv = new CsvMapper();

    /** What an export wrote: each table's file and its number of rows, in the order written; whether the trace was whole. */
    public record Summary(Map<Path, Long> rowsByFile, TraceCompleteness completeness) {
    }

    /**
     * Exports {@code trace} into {@code dir} (made if missing; files of the same names are replaced).
     *
     * @throws TraceFormatException if the trace cannot be read: the message names the file and line
     * @throws IOException          if a table cannot be written
     */
    public Summary export(Path trace, Path dir) throws TraceFormatException, IOException {
        try (TraceLines lines = TraceLines.open(trace)) {
            // The trace is opened (and its size checked) before anything is made in dir.
            Files.createDirectories(dir);
            try (Tables tables = new Tables(dir)) {
                TraceCompleteness completeness = copy(lines, tables);
                return new Summary(tables.rowCounts(), completeness);
            }
        }
    }

    /** Every line after the header into its table, read under the trace's limits (TraceLines). */
    private TraceCompleteness copy(TraceLines lines, Tables tables) throws IOException, TraceFormatException {
        TraceHeader header = lines.header();
        for (TraceHeader.Robot robot : header.robots()) {
            tables.write(TraceTables.ROBOTS, json.valueToTree(robot));
        }
        long lastLine = 1;
        boolean ended = false;
        TraceLines.Line line;
        while ((line = lines.next()) != null) {
            lastLine = line.number();
            String event = line.node().path("ev").asText("");
            ended = event.equals("end");
            if (ended) {
                tables.write(TraceTables.RUN, runRow(header, line.node()));
            } else {
                CsvTable table = tables.forEvent(event);
                if (table != null) {
                    tables.write(table, line.node());
                }
            }
        }
        return new TraceCompleteness(ended, lastLine);
    }

    /** The one row of the run table: the end line with the header's scenario and seed. */
    private JsonNode runRow(TraceHeader header, JsonNode end) {
        ObjectNode row = json.createObjectNode();
        row.put("scenario", header.scenario());
        row.put("seed", header.seed());
        row.set("t", end.path("t"));
        row.set("reason", end.path("reason"));
        return row;
    }

    /** The open CSV writers, one per table, made on first use so every table has its header row. */
    private final class Tables implements Closeable {
        private final Path dir;
        private final Map<CsvTable, SequenceWriter> writers = new LinkedHashMap<>();
        private final Map<CsvTable, Long> rows = new LinkedHashMap<>();
        private final Map<String, CsvTable> byEvent = new LinkedHashMap<>();

        Tables(Path dir) throws IOException {
            this.dir = dir;
            List<CsvTable> all = new ArrayList<>();
            all.add(TraceTables.ROBOTS);
            all.add(TraceTables.RUN);
            all.addAll(TraceTables.EVENTS);
            for (CsvTable table : all) {
                CsvSchema.Builder schema = CsvSchema.builder().setUseHeader(true);
                for (String column : table.headers()) {
                    schema.addColumn(column);
                }
                writers.put(table, csv.writer(schema.build())
                        .writeValues(Files.newBufferedWriter(dir.resolve(table.fileName()), StandardCharsets.UTF_8)));
                rows.put(table, 0L);
            }
            for (CsvTable table : TraceTables.EVENTS) {
                byEvent.put(table.event(), table);
            }
        }

        CsvTable forEvent(String event) {
            return byEvent.get(event);
        }

        void write(CsvTable table, JsonNode line) throws IOException {
            List<String> cells = new ArrayList<>(table.columns().size());
            for (CsvTable.Column column : table.columns()) {
                cells.add(cell(line.at(column.field())));
            }
            writers.get(table).write(cells);
            rows.merge(table, 1L, Long::sum);
        }

        Map<Path, Long> rowCounts() {
            Map<Path, Long> counts = new LinkedHashMap<>();
            rows.forEach((table, n) -> counts.put(dir.resolve(table.fileName()), n));
            return counts;
        }

        @Override
        public void close() throws IOException {
            IOException first = null;
            for (SequenceWriter writer : writers.values()) {
                try {
                    writer.close();
                } catch (IOException e) {
                    first = first != null ? first : e;
                }
            }
            if (first != null) {
                throw first;
            }
        }
    }

    /** A field's cell: empty if absent, its text if a single value, else its JSON. */
    private static String cell(JsonNode value) {
        if (value.isMissingNode() || value.isNull()) {
            return "";
        }
        return value.isValueNode() ? value.asText() : value.toString();
    }
}
