package org.starl.sweep;

import java.nio.file.Files;
import java.nio.file.Path;
import java.sql.Connection;
import java.sql.DriverManager;
import java.sql.PreparedStatement;
import java.sql.SQLException;
import java.sql.Statement;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.stream.Collectors;

/**
 * A results table made up for a test: rows of known app, team, parameters and measures (the
 * other columns filled in plausibly), written as the local sweep writes it
 * ({@code results.duckdb}), as one Parquet file, or as a Spark job's directory of part files.
 */
public final class SyntheticSweep {
    /** A number parameter. */
    public static final Column NETWORK_LOSS = new Column("network_loss", Column.Type.DOUBLE, "the radio's loss rate");
    /** A text parameter. */
    public static final Column LAYOUT = new Column("layout", Column.Type.VARCHAR, "the waypoints' layout");
    /** The app of every row. */
    public static final String APP = "tour.starl";
    /** Two teams: in the report's order, drones first. */
    public static final String DRONE = "ardrone2 x1";
    public static final String CREATES = "irobot-create x2";

    private final RowSchema schema;
    private final List<RunRow> rows = new ArrayList<>();

    public SyntheticSweep(List<Column> parameters) {
        this.schema = new RowSchema(parameters);
    }

    /**
     * A sweep of 28 runs over {@link #NETWORK_LOSS} and {@link #LAYOUT}, whose report the tests
     * know by heart:
     * <ul>
     * <li>Creates, loss 0.0, grid: 10 runs, 7 meet the goal; 8 finish, in 10, 11, ..., 17 s;
     *     one run has 2 violations, one has 1.</li>
     * <li>Creates, loss 0.2, ring: 10 runs, 3 meet the goal; 5 finish, in 20, 22, ..., 28 s.</li>
     * <li>Drone, loss 0.0, grid: 4 runs, all meet the goal, in 5, 6, 7, 8 s.</li>
     * <li>Drone, loss 0.2, grid: 4 runs, none meets the goal; 2 finish, in 9 and 10 s.</li>
     * </ul>
     */
    public static SyntheticSweep known() {
        SyntheticSweep sweep = new SyntheticSweep(List.of(NETWORK_LOSS, LAYOUT));
        List<Object> lossless = List.of(0.0, "grid");
        for (int i = 0; i < 8; i++) {
            sweep.add(APP, CREATES, lossless, 10.0 + i, i == 0 ? 2 : i == 3 ? 1 : 0, i < 7);
        }
        sweep.addMany(2, APP, CREATES, lossless, null, 0, false);
        List<Object> lossy = List.of(0.2, "ring");
        for (int i = 0; i < 5; i++) {
            sweep.add(APP, CREATES, lossy, 20.0 + 2 * i, 0, i < 3);
        }
        sweep.addMany(5, APP, CREATES, lossy, null, 0, false);
        for (int i = 0; i < 4; i++) {
            sweep.add(APP, DRONE, lossless, 5.0 + i, 0, true);
        }
        sweep.add(APP, DRONE, List.of(0.2, "grid"), 9.0, 0, false);
        sweep.add(APP, DRONE, List.of(0.2, "grid"), 10.0, 0, false);
        sweep.addMany(2, APP, DRONE, List.of(0.2, "grid"), null, 0, false);
        return sweep;
    }

    public RowSchema schema() {
        return schema;
    }

    /**
     * Adds a run: its app, team and parameter values; its time to allDone (null: it ran into the
     * time limit), its violations (all of D1) and whether it met the goal.
     */
    public SyntheticSweep add(String app, String team, List<Object> parameters, Double allDoneS, int violations,
            boolean goalMet) {
        int run = rows.size();
        List<Object> values = new ArrayList<>();
        values.add(run);
        values.add("{\"scenario\":\"tour.json\",\"seed\":" + run + "}");
        values.add("tour");
        values.add("tour.json");
        values.add(app);
        values.add(team);
        values.add(team.startsWith("ardrone2") ? 1 : 2);
        values.add((long) run);
        values.addAll(parameters);
        values.add(allDoneS == null ? "until" : "allDone");
        values.add(allDoneS == null ? 60.0 : allDoneS);
        values.add(allDoneS);
        values.add(0);
        values.add(100L + run);
        values.add((long) run % 7);
        values.add(team.startsWith("ardrone2") ? null : 120.5 + run);
        values.add(violations);
        values.add(violations);
        values.addAll(Collections.nCopies(4, 0));
        values.add(goalMet);
        values.add(goalMet ? null : "allDone");
        values.add(0.25);
        values.add(null);
        rows.add(new RunRow(schema, values));
        return this;
    }

    /** Adds {@code count} runs alike but for their numbers. */
    public SyntheticSweep addMany(int count, String app, String team, List<Object> parameters, Double allDoneS,
            int violations, boolean goalMet) {
        for (int i = 0; i < count; i++) {
            add(app, team, parameters, allDoneS, violations, goalMet);
        }
        return this;
    }

    public int size() {
        return rows.size();
    }

    /** Writes {@code dir/results.duckdb} with the table {@code runs}. */
    public Path writeDatabase(Path dir) throws SQLException {
        Path file = dir.resolve(ResultsTable.DATABASE);
        try (Connection connection = DriverManager.getConnection("jdbc:duckdb:" + file)) {
            fill(connection);
        }
        return file;
    }

    /** Writes {@code dir/runs.parquet}, one file, as the local sweep's {@code COPY} does. */
    public Path writeParquetFile(Path dir) throws SQLException {
        Path file = dir.resolve(ResultsTable.PARQUET);
        copy("SELECT * FROM runs ORDER BY run", file);
        return file;
    }

    /**
     * Writes {@code dir/runs.parquet} as a Spark job does: a directory of {@code parts} part files
     * (run modulo parts), each with its checksum beside it, and {@code _SUCCESS}.
     */
    public Path writeParquetParts(Path dir, int parts) throws Exception {
        Path directory = Files.createDirectories(dir.resolve(ResultsTable.PARQUET));
        for (int part = 0; part < parts; part++) {
            String name = String.format("part-%05d-3f2a-c000.snappy.parquet", part);
            copy("SELECT * FROM runs WHERE run % " + parts + " = " + part + " ORDER BY run", directory.resolve(name));
            Files.writeString(directory.resolve("." + name + ".crc"), "not a parquet file");
        }
        Files.writeString(directory.resolve("_SUCCESS"), "");
        return directory;
    }

    /** Writes the result of {@code select} over the table as one Parquet file. */
    public void copy(String select, Path file) throws SQLException {
        try (Connection connection = DriverManager.getConnection("jdbc:duckdb:");
                Statement statement = connection.createStatement()) {
            fill(connection);
            statement.execute("COPY (" + select + ") TO '" + file.toAbsolutePath() + "' (FORMAT PARQUET)");
        }
    }

    private void fill(Connection connection) throws SQLException {
        try (Statement statement = connection.createStatement()) {
            statement.execute("CREATE TABLE runs (" + schema.columns().stream()
                    .map(c -> c.name() + " " + c.type().sql()).collect(Collectors.joining(", ")) + ")");
        }
        String marks = schema.columns().stream().map(c -> "?").collect(Collectors.joining(", "));
        try (PreparedStatement insert = connection.prepareStatement("INSERT INTO runs VALUES (" + marks + ")")) {
            for (RunRow row : rows) {
                for (int i = 0; i < row.values().size(); i++) {
                    insert.setObject(i + 1, row.values().get(i));
                }
                insert.addBatch();
            }
            insert.executeBatch();
        }
    }
}
