package org.starl.sweep.report;

import java.sql.ResultSet;
import java.sql.ResultSetMetaData;
import java.sql.SQLException;
import java.sql.Statement;
import java.util.ArrayList;
import java.util.List;
import org.starl.sim.text.Counted;
import org.starl.sweep.ResultsException;
import org.starl.sweep.ResultsSource;

/**
 * One SQL text run against a sweep's results, where {@value ResultsSource#TABLE} is the table
 * of runs, its result written as an aligned plain-text table: the column names, then at most
 * so many rows, then how many more there were. The SQL is DuckDB's.
 */
public final class SweepQuery {
    /** What a missing value is written as. */
    static final String NULL = "null";

    private SweepQuery() {
    }

    /**
     * Runs {@code sql} on {@code source} and returns its result as text: the table of its first
     * {@code maxRows} rows then {@code ... and K more rows}, or for a statement without rows
     * {@code OK} (with the rows it changed, if any).
     *
     * @throws ResultsException ({@link ResultsException.Kind#QUERY}) if the text is blank or
     *         DuckDB refuses it; the message is DuckDB's
     */
    public static String run(ResultsSource source, String sql, int maxRows) throws ResultsException {
        if (maxRows < 0) {
            throw new IllegalArgumentException("maxRows is " + maxRows + "; it must be 0 or more");
        }
        if (sql == null || sql.isBlank()) {
            throw new ResultsException(ResultsException.Kind.QUERY, "no query: the SQL text is empty");
        }
        try (Statement statement = source.connection().createStatement()) {
            if (!statement.execute(sql)) {
                int changed = statement.getUpdateCount();
                return changed > 0 ? "OK, " + Counted.of(changed, "row") + " changed\n" : "OK\n";
            }
            try (ResultSet rows = statement.getResultSet()) {
                return render(rows, maxRows);
            }
        } catch (SQLException e) {
            throw new ResultsException(ResultsException.Kind.QUERY, "the query failed: " + e.getMessage());
        }
    }

    private static String render(ResultSet rows, int maxRows) throws SQLException {
        ResultSetMetaData meta = rows.getMetaData();
        int columns = meta.getColumnCount();
        List<String> header = new ArrayList<>(columns);
        for (int c = 1; c <= columns; c++) {
            header.add(meta.getColumnLabel(c));
        }
        TextTable table = new TextTable(header);
        long more = 0;
        while (rows.next()) {
            if (table.rowCount() >= maxRows) {
                more++;
                continue;
            }
            List<String> cells = new ArrayList<>(columns);
            boolean[] isNumber = new boolean[columns];
            for (int c = 1; c <= columns; c++) {
                Object value = rows.getObject(c);
                // A null leaves the column's alignment to its other cells.
                isNumber[c - 1] = value == null || value instanceof Number;
                cells.add(text(rows, c, value));
            }
            table.add(cells, isNumber);
        }
        StringBuilder text = new StringBuilder(table.render());
        if (table.rowCount() == 0 && more == 0) {
            text.append("(no rows)\n");
        }
        if (more > 0) {
            text.append("... and ").append(Counted.of(more, "more row")).append('\n');
        }
        return text.toString();
    }

    private static String text(ResultSet rows, int column, Object value) throws SQLException {
        if (value == null) {
            return NULL;
        }
        if (value instanceof Double number) {
            return Numbers.plain(number);
        }
        if (value instanceof Number || value instanceof Boolean || value instanceof String) {
            return value.toString();
        }
        // Lists, structs, dates and the like: as DuckDB writes them.
        return rows.getString(column);
    }
}
