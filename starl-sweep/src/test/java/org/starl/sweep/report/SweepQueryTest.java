package org.starl.sweep.report;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.catchThrowableOfType;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.starl.sweep.ResultsException;
import org.starl.sweep.ResultsSource;
import org.starl.sweep.SyntheticSweep;

/** Queries against the known table: the text table they print, the rows they leave out, and DuckDB's words for a bad one. */
class SweepQueryTest {
    @TempDir
    Path dir;
    ResultsSource source;

    @BeforeEach
    void open() throws Exception {
        SyntheticSweep.known().writeDatabase(dir);
        source = ResultsSource.open(dir);
    }

    @AfterEach
    void close() throws Exception {
        source.close();
    }

    @Test
    void printsAnAlignedTableWithNumbersToTheRight() throws Exception {
        String text = SweepQuery.run(source, "SELECT team, network_loss, count(*) AS runs,"
                + " avg(goal_met::INTEGER) AS rate FROM runs GROUP BY ALL ORDER BY ALL", 10);
        assertThat(text).isEqualTo("""
                team              network_loss  runs  rate
                ----------------  ------------  ----  ----
                ardrone2 x1                0.0     4   1.0
                ardrone2 x1                0.2     4   0.0
                irobot-create x2           0.0    10   0.7
                irobot-create x2           0.2    10   0.3
                """);
    }

    @Test
    void showsNullsAsNull() throws Exception {
        String text = SweepQuery.run(source, "SELECT run, all_done_s, goal_missed FROM runs"
                + " WHERE network_loss = 0 AND team LIKE 'irobot%' ORDER BY run DESC LIMIT 3", 10);
        assertThat(text).isEqualTo("""
                run  all_done_s  goal_missed
                ---  ----------  -----------
                  9        null  allDone
                  8        null  allDone
                  7        17.0  allDone
                """);
    }

    @Test
    void printsAtMostSoManyRowsThenCountsTheRest() throws Exception {
        assertThat(SweepQuery.run(source, "SELECT run FROM runs ORDER BY run", 3))
                .isEqualTo("run\n---\n  0\n  1\n  2\n... and 25 more rows\n");
        assertThat(SweepQuery.run(source, "SELECT run FROM runs ORDER BY run", 27)).endsWith("\n 26\n... and 1 more row\n");
        assertThat(SweepQuery.run(source, "SELECT run FROM runs ORDER BY run", 28)).endsWith("\n 27\n")
                .doesNotContain("more");
        assertThat(SweepQuery.run(source, "SELECT run FROM runs", 0)).isEqualTo("run\n---\n... and 28 more rows\n");
    }

    @Test
    void saysWhenThereAreNoRows() throws Exception {
        assertThat(SweepQuery.run(source, "SELECT run, seed FROM runs WHERE violations > 99", 10))
                .isEqualTo("run  seed\n---  ----\n(no rows)\n");
    }

    @Test
    void aBadQueryGivesDuckDbsMessageWithoutAStackTrace() {
        ResultsException error = catchThrowableOfType(ResultsException.class,
                () -> SweepQuery.run(source, "SELEC run FROM runs", 10));
        assertThat(error.kind()).isEqualTo(ResultsException.Kind.QUERY);
        assertThat(error.getMessage()).startsWith("the query failed: Parser Error: syntax error at or near \"SELEC\"")
                .contains("LINE 1: SELEC run FROM runs").doesNotContain("\tat ").doesNotContain("java.");
        assertThatThrownBy(() -> SweepQuery.run(source, "SELECT loss FROM runs", 10)).isInstanceOf(ResultsException.class)
                .hasMessageStartingWith("the query failed: Binder Error: Referenced column \"loss\" not found")
                .hasMessageContaining("Candidate bindings").hasMessageContaining("LINE 1: SELECT loss FROM runs");
        assertThatThrownBy(() -> SweepQuery.run(source, "  \n", 10)).isInstanceOf(ResultsException.class)
                .hasMessage("no query: the SQL text is empty");
    }

    @Test
    void aQueryCannotChangeTheResults() throws Exception {
        assertThatThrownBy(() -> SweepQuery.run(source, "DELETE FROM results.runs", 10))
                .isInstanceOf(ResultsException.class).hasMessageContaining("read-only");
        assertThat(SweepQuery.run(source, "SELECT count(*) AS n FROM runs", 10)).isEqualTo("n\n--\n28\n");
    }

    @Test
    void aStatementWithoutRowsSaysOk() throws Exception {
        assertThat(SweepQuery.run(source, "CREATE TEMP TABLE slow AS SELECT * FROM runs WHERE all_done_s > 20", 10))
                .startsWith("OK");
        assertThat(SweepQuery.run(source, "SELECT count(*) AS slow FROM slow", 10)).isEqualTo("slow\n----\n   4\n");
    }

    @Test
    void everyExampleOfTheDocsRuns() throws Exception {
        String docs = Files.readString(Path.of("..", "docs", "sweeps.md"));
        Matcher example = Pattern.compile("(?m)^starl sweep query \\S+ \"([^\"]+)\"$").matcher(docs);
        List<String> queries = new ArrayList<>();
        while (example.find()) {
            queries.add(example.group(1));
        }
        assertThat(queries).hasSizeGreaterThanOrEqualTo(3);
        for (String sql : queries) {
            String text = SweepQuery.run(source, sql, 100);
            assertThat(text).as(sql).doesNotContain("(no rows)").contains("\n---");
        }
        // The last one gives the report's medians and 90th percentiles.
        assertThat(SweepQuery.run(source, queries.get(queries.size() - 1), 10)).isEqualTo("""
                app         team              median_s  p90_s  not_finished
                ----------  ----------------  --------  -----  ------------
                tour.starl  ardrone2 x1            7.5    9.5             2
                tour.starl  irobot-create x2      16.0   25.6             7
                """);
    }
}
