package org.starl.sweep;

import java.nio.file.Files;
import java.nio.file.Path;
import java.sql.Connection;
import java.sql.DriverManager;
import java.sql.PreparedStatement;
import java.sql.ResultSet;
import java.sql.SQLException;
import java.sql.Statement;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.StringJoiner;
import org.duckdb.DuckDBAppender;
import org.duckdb.DuckDBConnection;

/**
 * The results of a local sweep, written as they come: the embedded DuckDB database
 * {@code DIR/results.duckdb}, table {@code runs} (one row per finished run, the columns of the
 * sweep's {@link RowSchema}) and table {@code sweep} (which sweep the directory holds), then its
 * Parquet copy {@code DIR/runs.parquet}. Each row is committed when its run ends, so a sweep
 * stopped at any point keeps every finished run, and a rerun skips them.
 */
public final class ResultsTable implements AutoCloseable {
    /** The database's file in a sweep's directory. */
    public static final String DATABASE = "results.duckdb";
    /** The Parquet copy of the table in a sweep's directory. */
    public static final String PARQUET = "runs.parquet";

    private final Path dir;
    private final Connection connection;

    private ResultsTable(Path dir, Connection connection) {
        this.dir = dir;
        this.connection = connection;
    }

    /**
     * Opens (or makes) the table of {@code sweep} in {@code dir}. A directory that holds the
     * results of another sweep, or of this sweep file since changed, is refused: its rows would not
     * be this sweep's.
     */
    public static ResultsTable open(Path dir, Sweep sweep) throws SweepException {
        Path database = dir.resolve(DATABASE);
        try {
            Files.createDirectories(dir);
        } catch (java.io.IOException e) {
            throw new SweepException(dir, 0, 0, "", "cannot make the sweep's directory: " + e.getMessage());
        }
        String fingerprint = fingerprint(sweep);
        Connection connection = null;
        try {
            connection = DriverManager.getConnection("jdbc:duckdb:" + database.toAbsolutePath());
            try (Statement statement = connection.createStatement()) {
                statement.execute("CREATE TABLE IF NOT EXISTS sweep (name VARCHAR, sweep_file VARCHAR, runs INTEGER, "
                        + "fingerprint VARCHAR)");
                try (ResultSet held = statement.executeQuery("SELECT name, sweep_file, fingerprint FROM sweep")) {
                    if (held.next()) {
                        if (!held.getString(3).equals(fingerprint)) {
                            throw new SweepException(database, 0, 0, "", String.format(Locale.ROOT,
                                    "holds the results of sweep '%s' (%s) as it was when they were made; the sweep "
                                            + "file, a scenario or a program has changed since, so its rows would not be this sweep's: "
                                            + "give another directory (-o), or delete %s to start again",
                                    held.getString(1), held.getString(2), dir));
                        }
                    } else {
                        try (PreparedStatement info = connection.prepareStatement("INSERT INTO sweep VALUES (?, ?, ?, ?)")) {
                            info.setString(1, sweep.name());
                            info.setString(2, sweep.file().toString());
                            info.setInt(3, sweep.runs().size());
                            info.setString(4, fingerprint);
                            info.executeUpdate();
                        }
                    }
                }
                StringJoiner columns = new StringJoiner(", ", "CREATE TABLE IF NOT EXISTS runs (", ")");
                for (Column column : sweep.schema().columns()) {
                    columns.add(column.name() + " " + column.type().sql());
                }
                statement.execute(columns.toString());
            }
            return new ResultsTable(dir, connection);
        } catch (SQLException e) {
            closeQuietly(connection);
            throw new SweepException(database, 0, 0, "", "cannot open the results database: " + e.getMessage());
        } catch (SweepException e) {
            closeQuietly(connection);
            throw e;
        }
    }

    /** The keys of the runs finished already, by run number: what a resume skips. */
    public Map<Integer, String> finished() throws SQLException {
        Map<Integer, String> keys = new HashMap<>();
        try (Statement statement = connection.createStatement();
             ResultSet rows = statement.executeQuery("SELECT run, run_key FROM runs")) {
            while (rows.next()) {
                keys.put(rows.getInt(1), rows.getString(2));
            }
        }
        return keys;
    }

    /** How many runs in the table failed: missed the goal, violated a property, or a program stopped. */
    public synchronized int failedRuns() throws SQLException {
        try (Statement statement = connection.createStatement();
             ResultSet count = statement.executeQuery(
                     "SELECT count(*) FROM runs WHERE NOT goal_met OR violations > 0 OR stopped > 0")) {
            count.next();
            return count.getInt(1);
        }
    }

    /** Adds one finished run's row, committed at once. */
    public void add(RunRow row) throws SQLException {
        addAll(List.of(row));
    }

    /**
     * Adds finished runs' rows, committed together. Through DuckDB's appender, which writes rows
     * into the table's columns directly: an {@code INSERT} per row costs about 2 ms, as much as
     * a short run, and would make the table the sweep's bottleneck.
     */
    public synchronized void addAll(List<RunRow> rows) throws SQLException {
        try (DuckDBAppender appender = connection.unwrap(DuckDBConnection.class).createAppender("runs")) {
            for (RunRow row : rows) {
                appender.beginRow();
                for (Object value : row.values()) {
                    if (value == null) {
                        appender.appendNull();
                    } else if (value instanceof Integer number) {
                        appender.append(number.intValue());
                    } else if (value instanceof Long number) {
                        appender.append(number.longValue());
                    } else if (value instanceof Double number) {
                        appender.append(number.doubleValue());
                    } else if (value instanceof Boolean flag) {
                        appender.append(flag.booleanValue());
                    } else {
                        appender.append((String) value);
                    }
                }
                appender.endRow();
            }
            appender.flush();
        }
    }

    /** Writes {@code DIR/runs.parquet}: every row, in run order. */
    public synchronized Path exportParquet() throws SQLException {
        Path parquet = dir.resolve(PARQUET);
        try (Statement statement = connection.createStatement()) {
            statement.execute("COPY (SELECT * FROM runs ORDER BY run) TO '" + parquet.toAbsolutePath().toString()
                    .replace("'", "''") + "' (FORMAT PARQUET)");
        }
        return parquet;
    }

    @Override
    public synchronized void close() throws SQLException {
        connection.close();
    }

    /**
     * What makes rows this sweep's: the bytes of the sweep file, its scenarios and their programs
     * (the digest of its {@link SweepBundle}), so that a changed file of any of them starts anew.
     */
    static String fingerprint(Sweep sweep) {
        return SweepBundle.of(sweep).digest();
    }

    private static void closeQuietly(Connection connection) {
        if (connection != null) {
            try {
                connection.close();
            } catch (SQLException e) {
                // Closing after a failure: the failure is the news.
            }
        }
    }
}
