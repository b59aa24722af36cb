package org.starl.sweep;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.catchThrowableOfType;

import java.nio.file.Files;
import java.nio.file.Path;
import java.sql.Connection;
import java.sql.DriverManager;
import java.sql.ResultSet;
import java.sql.SQLException;
import java.sql.Statement;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Opening a sweep's directory: from its database or its Parquet, with its parameter columns, or a clear error. */
class ResultsSourceTest {
    @TempDir
    Path dir;

    @Test
    void readsTheDatabaseAndTellsTheParameterColumnsInOrder() throws Exception {
        SyntheticSweep.known().writeDatabase(dir);
        try (ResultsSource source = ResultsSource.open(dir)) {
            assertThat(source.origin()).isEqualTo(dir.resolve("results.duckdb"));
            assertThat(source.parameterColumns()).extracting(Column::name, Column::type).containsExactly(
                    org.assertj.core.groups.Tuple.tuple("network_loss", Column.Type.DOUBLE),
                    org.assertj.core.groups.Tuple.tuple("layout", Column.Type.VARCHAR));
            assertThat(source.schema().columns()).extracting(Column::name)
                    .isEqualTo(SyntheticSweep.known().schema().columns().stream().map(Column::name).toList());
            assertThat(count(source, "SELECT count(*) FROM runs")).isEqualTo(28);
            assertThat(count(source, "SELECT count(*) FROM runs WHERE goal_met")).isEqualTo(14);
        }
    }

    @Test
    void leavesTheDatabaseAsItWas() throws Exception {
        Path database = SyntheticSweep.known().writeDatabase(dir);
        byte[] before = Files.readAllBytes(database);
        try (ResultsSource source = ResultsSource.open(dir)) {
            for (String write : List.of("DELETE FROM results.runs", "INSERT INTO results.runs SELECT * FROM runs",
                    "DROP TABLE results.runs")) {
                try (Statement statement = source.connection().createStatement()) {
                    assertThatThrownBy(() -> statement.execute(write)).as(write)
                            .isInstanceOf(SQLException.class).hasMessageContaining("read-only");
                }
            }
        }
        assertThat(Files.readAllBytes(database)).isEqualTo(before);
        // And another process of the sweep could go on writing it: the source holds no lock once closed.
        try (Connection writer = DriverManager.getConnection("jdbc:duckdb:" + database);
                Statement statement = writer.createStatement()) {
            statement.execute("DELETE FROM runs WHERE run = 0");
        }
    }

    @Test
    void prefersTheDatabaseToTheParquetCopy() throws Exception {
        SyntheticSweep.known().writeDatabase(dir);
        new SyntheticSweep(List.of()).add("other.starl", "x", List.of(), 1.0, 0, true).writeParquetFile(dir);
        try (ResultsSource source = ResultsSource.open(dir)) {
            assertThat(source.origin().getFileName().toString()).isEqualTo("results.duckdb");
            assertThat(count(source, "SELECT count(*) FROM runs")).isEqualTo(28);
        }
    }

    @Test
    void readsOneParquetFile() throws Exception {
        SyntheticSweep.known().writeParquetFile(dir);
        try (ResultsSource source = ResultsSource.open(dir)) {
            assertThat(source.origin()).isEqualTo(dir.resolve("runs.parquet"));
            assertThat(source.parameterColumns()).extracting(Column::name).containsExactly("network_loss", "layout");
            assertThat(count(source, "SELECT count(*) FROM runs")).isEqualTo(28);
        }
    }

    @Test
    void readsADirectoryOfPartFilesAndNothingElseInIt() throws Exception {
        Path parts = SyntheticSweep.known().writeParquetParts(dir, 3);
        assertThat(Files.list(parts).map(p -> p.getFileName().toString()))
                .contains("_SUCCESS", ".part-00000-3f2a-c000.snappy.parquet.crc");
        try (ResultsSource source = ResultsSource.open(dir)) {
            assertThat(source.origin()).isEqualTo(parts);
            assertThat(source.parameterColumns()).extracting(Column::name).containsExactly("network_loss", "layout");
            assertThat(count(source, "SELECT count(*) FROM runs")).isEqualTo(28);
            assertThat(count(source, "SELECT count(DISTINCT run) FROM runs")).isEqualTo(28);
            assertThat(count(source, "SELECT sum(violations) FROM runs")).isEqualTo(3);
        }
    }

    @Test
    void aSweepOfSeedsAloneHasNoParameterColumns() throws Exception {
        new SyntheticSweep(List.of()).add("a.starl", "x", List.of(), 1.0, 0, true).writeDatabase(dir);
        try (ResultsSource source = ResultsSource.open(dir)) {
            assertThat(source.parameterColumns()).isEmpty();
        }
    }

    @Test
    void aMissingDirectoryIsNamed() {
        Path missing = dir.resolve("no-such-sweep");
        ResultsException error = catchThrowableOfType(ResultsException.class, () -> ResultsSource.open(missing));
        assertThat(error.kind()).isEqualTo(ResultsException.Kind.NOT_FOUND);
        assertThat(error.getMessage()).isEqualTo(missing + ": no such directory");
    }

    @Test
    void aDirectoryWithoutResultsSaysWhatWasLookedFor() throws Exception {
        Files.writeString(dir.resolve("sweep.json"), "{}");
        ResultsException error = catchThrowableOfType(ResultsException.class, () -> ResultsSource.open(dir));
        assertThat(error.kind()).isEqualTo(ResultsException.Kind.NOT_FOUND);
        assertThat(error.getMessage()).startsWith(dir + ": no results here")
                .contains("results.duckdb").contains("runs.parquet");
    }

    @Test
    void aDirectoryOfNoPartFilesIsNamed() throws Exception {
        Path parts = Files.createDirectories(dir.resolve("runs.parquet"));
        Files.writeString(parts.resolve("_SUCCESS"), "");
        assertThatThrownBy(() -> ResultsSource.open(dir)).isInstanceOf(ResultsException.class)
                .hasMessage(parts + ": a directory without part files (*.parquet)");
    }

    @Test
    void aParquetFromElsewhereWithoutTheGoalIsRefusedByNameAndColumns() throws Exception {
        Path file = dir.resolve("runs.parquet");
        SyntheticSweep.known().copy("SELECT * EXCLUDE (goal_met, goal_missed) FROM runs", file);
        ResultsException error = catchThrowableOfType(ResultsException.class, () -> ResultsSource.open(dir));
        assertThat(error.kind()).isEqualTo(ResultsException.Kind.INVALID);
        assertThat(error.getMessage())
                .isEqualTo(file + ": not a sweep's results table; it lacks the columns goal_met, goal_missed");
    }

    @Test
    void aColumnOfTheWrongTypeIsNamed() throws Exception {
        SyntheticSweep.known().copy("SELECT * REPLACE (CAST(goal_met AS VARCHAR) AS goal_met) FROM runs",
                dir.resolve("runs.parquet"));
        assertThatThrownBy(() -> ResultsSource.open(dir)).isInstanceOf(ResultsException.class)
                .hasMessageEndingWith("runs.parquet: a column of the wrong type: goal_met is VARCHAR, not BOOLEAN");
    }

    @Test
    void aDatabaseWithoutTheTableIsNamed() throws Exception {
        Path database = dir.resolve("results.duckdb");
        try (Connection connection = DriverManager.getConnection("jdbc:duckdb:" + database);
                Statement statement = connection.createStatement()) {
            statement.execute("CREATE TABLE progress (run INTEGER)");
        }
        ResultsException error = catchThrowableOfType(ResultsException.class, () -> ResultsSource.open(dir));
        assertThat(error.kind()).isEqualTo(ResultsException.Kind.INVALID);
        assertThat(error.getMessage()).isEqualTo(database + ": no table runs");
    }

    @Test
    void aFileThatIsNoDatabaseIsNamedWithoutAStackTrace() throws Exception {
        Path database = dir.resolve("results.duckdb");
        Files.writeString(database, "these are not the results you are looking for\n".repeat(200));
        ResultsException error = catchThrowableOfType(ResultsException.class, () -> ResultsSource.open(dir));
        assertThat(error.kind()).isEqualTo(ResultsException.Kind.INVALID);
        assertThat(error.getMessage()).startsWith(database + ": cannot be opened: ")
                .doesNotContain("\tat ").doesNotContain("java.sql");
    }

    @Test
    void aParameterColumnOfAnotherKindIsRefused() throws Exception {
        new SyntheticSweep(List.of()).add("a.starl", "x", List.of(), 1.0, 0, true).copy(
                "SELECT run, run_key, scenario, scenario_file, app, team, robots, seed, DATE '2024-01-01' AS day,"
                        + " * EXCLUDE (run, run_key, scenario, scenario_file, app, team, robots, seed) FROM runs",
                dir.resolve("runs.parquet"));
        assertThatThrownBy(() -> ResultsSource.open(dir)).isInstanceOf(ResultsException.class)
                .hasMessageEndingWith("runs.parquet: parameter column day is DATE;"
                        + " a parameter is a number (DOUBLE) or a text (VARCHAR)");
    }

    private static long count(ResultsSource source, String sql) throws SQLException {
        try (Statement statement = source.connection().createStatement();
                ResultSet result = statement.executeQuery(sql)) {
            result.next();
            return result.getLong(1);
        }
    }
}
