package org.starl.sweep;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.sql.Connection;
import java.sql.DriverManager;
import java.sql.ResultSet;
import java.sql.SQLException;
import java.sql.Statement;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.stream.Collectors;
import java.util.stream.Stream;

/**
 * A sweep's output directory opened for reading: an in-memory DuckDB connection in which the
 * view {@value #TABLE} holds the sweep's rows, from {@value ResultsTable#DATABASE} if the directory has it
 * (attached read-only, so nothing can change it), else from {@value ResultsTable#PARQUET}, a single file
 * (the local sweep's copy) or a directory of part files (a Spark job's output). Opening checks
 * that the table has every column of {@link RowSchema#LEADING} and {@link RowSchema#MEASURES}
 * with its type, and reads the parameter columns: those between {@code seed} and
 * {@code ended}.
 */
public final class ResultsSource implements AutoCloseable {
    /** The name of the table (in {@value ResultsTable#DATABASE}) and of the view (in {@link #connection()}). */
    public static final String TABLE = "runs";
    /** The name {@value ResultsTable#DATABASE} is attached under. */
    static final String ATTACHED = "results";

    private final Path dir;
    private final Path origin;
    private final Connection connection;
    private final List<Column> parameterColumns;

    private ResultsSource(Path dir, Path origin, Connection connection, List<Column> parameterColumns) {
        this.dir = dir;
        this.origin = origin;
        this.connection = connection;
        this.parameterColumns = List.copyOf(parameterColumns);
    }

    /**
     * Opens the results in {@code dir}.
     *
     * @throws ResultsException {@link ResultsException.Kind#NOT_FOUND} if {@code dir} is not a
     *         directory or holds neither table; {@link ResultsException.Kind#INVALID} if the
     *         table cannot be read or lacks a column of the results table
     */
    public static ResultsSource open(Path dir) throws ResultsException {
        if (!Files.isDirectory(dir)) {
            throw new ResultsException(ResultsException.Kind.NOT_FOUND, Files.exists(dir)
                    ? dir + ": not a directory; a sweep's results are a directory"
                    : dir + ": no such directory");
        }
        Path database = dir.resolve(ResultsTable.DATABASE);
        Path parquet = dir.resolve(ResultsTable.PARQUET);
        String from;
        Path origin;
        if (Files.isRegularFile(database)) {
            origin = database;
            from = null;
        } else if (Files.isRegularFile(parquet)) {
            origin = parquet;
            from = "read_parquet(" + literal(parquet) + ")";
        } else if (Files.isDirectory(parquet)) {
            origin = parquet;
            List<Path> parts = partFiles(parquet);
            if (parts.isEmpty()) {
                throw new ResultsException(ResultsException.Kind.NOT_FOUND,
                        parquet + ": a directory without part files (*.parquet)");
            }
            // The files themselves, not a glob: a directory's name may hold * or [.
            from = "read_parquet([" + parts.stream().map(ResultsSource::literal).collect(Collectors.joining(", ")) + "])";
        } else {
            throw new ResultsException(ResultsException.Kind.NOT_FOUND, dir + ": no results here; looked for "
                    + ResultsTable.DATABASE + " (a local sweep's database) and " + ResultsTable.PARQUET
                    + " (a Parquet file or a directory of part files)");
        }
        Connection connection = null;
        try {
            connection = DriverManager.getConnection("jdbc:duckdb:");
            if (from == null) {
                from = attach(connection, database);
            }
            try (Statement statement = connection.createStatement()) {
                statement.execute("CREATE VIEW " + TABLE + " AS SELECT * FROM " + from);
            } catch (SQLException e) {
                throw new ResultsException(ResultsException.Kind.INVALID, origin + ": cannot be read: " + e.getMessage());
            }
            List<Column> parameters = checkColumns(origin, describe(connection));
            return new ResultsSource(dir, origin, connection, parameters);
        } catch (SQLException e) {
            closeQuietly(connection);
            throw new ResultsException(ResultsException.Kind.INVALID, origin + ": cannot be read: " + e.getMessage());
        } catch (ResultsException | RuntimeException e) {
            closeQuietly(connection);
            throw e;
        }
    }

    /** Attaches the database read-only and returns its table, or says it has none. */
    private static String attach(Connection connection, Path database) throws ResultsException, SQLException {
        try (Statement statement = connection.createStatement()) {
            statement.execute("ATTACH " + literal(database) + " AS " + ATTACHED + " (READ_ONLY)");
        } catch (SQLException e) {
            throw new ResultsException(ResultsException.Kind.INVALID, database + ": cannot be opened: " + e.getMessage());
        }
        try (Statement statement = connection.createStatement();
                ResultSet tables = statement.executeQuery("SELECT count(*) FROM duckdb_tables() WHERE database_name = '"
                        + ATTACHED + "' AND table_name = '" + TABLE + "'")) {
            tables.next();
            if (tables.getLong(1) == 0) {
                throw new ResultsException(ResultsException.Kind.INVALID, database + ": no table " + TABLE);
            }
        }
        return ATTACHED + "." + TABLE;
    }

    /** The Parquet files of a directory of part files, by name: not hidden, not Spark's {@code _SUCCESS} and such. */
    private static List<Path> partFiles(Path directory) throws ResultsException {
        try (Stream<Path> files = Files.list(directory)) {
            return files.filter(f -> {
                String name = f.getFileName().toString();
                return name.endsWith(".parquet") && !name.startsWith(".") && !name.startsWith("_") && Files.isRegularFile(f);
            }).sorted().toList();
        } catch (IOException e) {
            throw new ResultsException(ResultsException.Kind.INVALID, directory + ": cannot be listed: " + e.getMessage());
        }
    }

    /** The view's columns and their DuckDB types, in order. */
    private static Map<String, String> describe(Connection connection) throws SQLException {
        Map<String, String> columns = new LinkedHashMap<>();
        try (Statement statement = connection.createStatement();
                ResultSet described = statement.executeQuery("DESCRIBE " + TABLE)) {
            while (described.next()) {
                columns.put(described.getString("column_name"), described.getString("column_type"));
            }
        }
        return columns;
    }

    /**
     * Checks that every fixed column is there with its type, and returns the parameter columns:
     * those between {@code seed} and {@code ended} that are not fixed ones.
     */
    static List<Column> checkColumns(Path origin, Map<String, String> columns) throws ResultsException {
        List<Column> fixed = new ArrayList<>(RowSchema.LEADING);
        fixed.addAll(RowSchema.MEASURES);
        List<String> missing = new ArrayList<>();
        List<String> mistyped = new ArrayList<>();
        for (Column column : fixed) {
            String type = columns.get(column.name());
            if (type == null) {
                missing.add(column.name());
            } else if (typeOf(type) != column.type()) {
                mistyped.add(column.name() + " is " + type + ", not " + column.type().sql());
            }
        }
        if (!missing.isEmpty()) {
            throw new ResultsException(ResultsException.Kind.INVALID, origin + ": not a sweep's results table; it lacks the "
                    + (missing.size() == 1 ? "column " : "columns ") + String.join(", ", missing));
        }
        if (!mistyped.isEmpty()) {
            throw new ResultsException(ResultsException.Kind.INVALID, origin + ": a column of the wrong type: "
                    + String.join("; ", mistyped));
        }
        List<String> names = new ArrayList<>(columns.keySet());
        int first = names.indexOf("seed") + 1;
        int end = names.indexOf("ended");
        List<Column> parameters = new ArrayList<>();
        for (String name : first < end ? names.subList(first, end) : List.<String>of()) {
            if (fixed.stream().anyMatch(c -> c.name().equals(name))) {
                continue;
            }
            if (!name.matches("[a-z][a-z0-9_]*")) {
                throw new ResultsException(ResultsException.Kind.INVALID, origin + ": parameter column '" + name
                        + "' is not a column name (a lower-case letter, then lower-case letters, digits and _)");
            }
            Column.Type type = typeOf(columns.get(name));
            if (type == null) {
                throw new ResultsException(ResultsException.Kind.INVALID, origin + ": parameter column " + name
                        + " is " + columns.get(name) + "; a parameter is a number (DOUBLE) or a text (VARCHAR)");
            }
            parameters.add(new Column(name, type, "a swept parameter, as the table holds it"));
        }
        return parameters;
    }

    /** The column type of a DuckDB type, or null for one the results table never uses. */
    static Column.Type typeOf(String duckDbType) {
        String type = duckDbType.trim().toUpperCase(Locale.ROOT);
        if (type.startsWith("DECIMAL")) {
            return Column.Type.DOUBLE;
        }
        return switch (type) {
            case "TINYINT", "SMALLINT", "INTEGER" -> Column.Type.INTEGER;
            case "BIGINT" -> Column.Type.BIGINT;
            case "DOUBLE", "FLOAT" -> Column.Type.DOUBLE;
            case "BOOLEAN" -> Column.Type.BOOLEAN;
            case "VARCHAR" -> Column.Type.VARCHAR;
            default -> null;
        };
    }

    /** A path as an SQL string literal. */
    private static String literal(Path path) {
        return "'" + path.toAbsolutePath().normalize().toString().replace("'", "''") + "'";
    }

    private static void closeQuietly(Connection connection) {
        if (connection != null) {
            try {
                connection.close();
            } catch (SQLException ignored) {
                // The error being reported is the one that matters.
            }
        }
    }

    /** The connection: {@value #TABLE} is the view of the rows; anything else it is asked stays in memory. */
    public Connection connection() {
        return connection;
    }

    /** The sweep's directory. */
    public Path dir() {
        return dir;
    }

    /** Where the rows come from: {@code DIR/results.duckdb} or {@code DIR/runs.parquet}. */
    public Path origin() {
        return origin;
    }

    /**
     * The parameter columns, in the table's order: DOUBLE or VARCHAR as a sweep writes them
     * (INTEGER, BIGINT or BOOLEAN in a table from elsewhere; the first two count as numbers).
     */
    public List<Column> parameterColumns() {
        return parameterColumns;
    }

    /** The table's schema: the fixed columns with these parameter columns. */
    public RowSchema schema() {
        return new RowSchema(parameterColumns);
    }

    /** Closes the connection; the files are left as they were. */
    @Override
    public void close() throws ResultsException {
        try {
            connection.close();
        } catch (SQLException e) {
            throw new ResultsException(ResultsException.Kind.INVALID, origin + ": cannot be closed: " + e.getMessage());
        }
    }
}
