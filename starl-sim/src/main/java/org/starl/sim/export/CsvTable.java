package org.starl.sim.export;

import com.fasterxml.jackson.core.JsonPointer;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;

/**
 * One table of an export: the file it is written to, the trace event whose lines become its
 * rows, and its columns, each taken from a field of the event's line.
 *
 * @param fileName the CSV file's name, e.g. {@code positions.csv}
 * @param event    the {@code ev} of the lines it holds
 * @param columns  its columns, in order
 */
public record CsvTable(String fileName, String event, List<Column> columns) {

    /** A column: its header and where its value is in an event's line. */
    public record Column(String header, JsonPointer field) {
    }

    public CsvTable {
        columns = Collections.unmodifiableList(new ArrayList<>(columns));
    }

    /**
     * A table whose columns are named by their field paths: {@code "t"} a top-level field,
     * {@code "target.x"} a field of an object (its header {@code target_x}).
     */
    static CsvTable of(String fileName, String event, String... fieldPaths) {
        List<Column> columns = new ArrayList<>();
        for (String path : fieldPaths) {
            columns.add(new Column(path.replace('.', '_'), JsonPointer.compile("/" + path.replace('.', '/'))));
        }
        return new CsvTable(fileName, event, columns);
    }

    /** The column headers, in order. */
    public List<String> headers() {
        List<String> headers = new ArrayList<>();
        for (Column column : columns) {
            headers.add(column.header());
        }
        return headers;
    }
}
