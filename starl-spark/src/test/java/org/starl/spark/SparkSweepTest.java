package org.starl.spark;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.stream.Stream;
import org.apache.spark.sql.Dataset;
import org.apache.spark.sql.Row;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.starl.sweep.Column;
import org.starl.sweep.KeepTraces;
import org.starl.sweep.LocalSweep;
import org.starl.sweep.ResultsSource;
import org.starl.sweep.RunExecutor;
import org.starl.sweep.RunRow;
import org.starl.sweep.RunSpec;
import org.starl.sweep.Sweep;
import org.starl.sweep.SweepLoader;
import org.starl.sweep.report.SweepReport;

class SparkSweepTest {
    /** The columns that differ between two runs of the same run: the wall time, and the kept trace's path. */
    private static final Set<String> NOT_COMPARED = Set.of("wall_s", "trace");

    @TempDir
    static Path shared;

    private static Path sweepFile;
    private static Path out;
    private static Result first;

    private record Result(int exitCode, String out, String err) {
    }

    @BeforeAll
    static void runTheSweepOnSpark() throws IOException {
        sweepFile = WallTourSweep.in(shared.resolve("repo"));
        out = shared.resolve("out");
        first = sparkSweep(sweepFile.toString(), out.toString());
    }

    @Test
    void everyRunGivesTheRowThatRunningItHereGives() throws Exception {
        assertThat(first.exitCode()).as(first.err()).isEqualTo(SparkSweep.EXIT_OK);
        Sweep sweep = new SweepLoader().load(sweepFile);
        assertThat(sweep.runs()).hasSize(4);
        RunExecutor executor = new RunExecutor(sweep);
        List<List<Object>> expected = new ArrayList<>();
        for (RunSpec spec : sweep.runs()) {
            expected.add(compared(sweep, executor.run(spec, null).values()));
        }

        Dataset<Row> table = LocalSpark.session().read().parquet(out.resolve("runs.parquet").toString()).orderBy("run");
        List<List<Object>> actual = new ArrayList<>();
        for (Row row : table.collectAsList()) {
            List<Object> values = new ArrayList<>();
            for (int c = 0; c < row.size(); c++) {
                values.add(row.get(c));
            }
            actual.add(compared(sweep, values));
        }

        assertThat(actual).containsExactlyElementsOf(expected);
        assertThat(actual).extracting(values -> values.get(sweep.schema().indexOf("network_loss")))
                .containsExactly(0.0, 0.0, 0.3, 0.3);
        assertThat(table.select("wall_s").as(org.apache.spark.sql.Encoders.DOUBLE()).collectAsList())
                .allMatch(wallS -> wallS > 0);
    }

    @Test
    void theParquetHasTheSweepsColumnsInOrderWithTheirTypes() throws Exception {
        assertThat(first.exitCode()).as(first.err()).isEqualTo(SparkSweep.EXIT_OK);
        Sweep sweep = new SweepLoader().load(sweepFile);

        Dataset<Row> table = LocalSpark.session().read().parquet(out.resolve("runs.parquet").toString());

        assertThat(table.schema()).isEqualTo(SparkSchema.of(sweep.schema()));
        assertThat(table.columns()).containsExactlyElementsOf(sweep.schema().columns().stream().map(Column::name).toList());
    }

    @Test
    void oneTaskPerRunByDefaultSoOnePartFileEach() throws IOException {
        assertThat(first.exitCode()).as(first.err()).isEqualTo(SparkSweep.EXIT_OK);
        assertThat(partFiles(out)).hasSize(4);
        assertThat(first.out()).contains("sweep tour-loss: 4 rows written to");
    }

    @Test
    void starlSweepReportReadsTheJobsTableAndWritesTheReportTheLocalSweepsTableGives(@TempDir Path local)
            throws Exception {
        assertThat(first.exitCode()).as(first.err()).isEqualTo(SparkSweep.EXIT_OK);
        Sweep sweep = new SweepLoader().load(sweepFile);
        new LocalSweep(sweep, local, 2, KeepTraces.none).run(LocalSweep.Listener.SILENT);

        try (ResultsSource fromSpark = ResultsSource.open(out); ResultsSource fromLocal = ResultsSource.open(local)) {
            assertThat(fromSpark.origin()).isEqualTo(out.resolve("runs.parquet"));
            assertThat(fromSpark.parameterColumns()).isEqualTo(fromLocal.parameterColumns());
            SweepReport.write(fromSpark, out);
            SweepReport.write(fromLocal, local);
        }

        assertThat(Files.readString(out.resolve(SweepReport.REPORT)))
                .isEqualTo(Files.readString(local.resolve(SweepReport.REPORT)))
                .contains("By network_loss");
    }

    @Test
    void anExistingTableIsKeptWithoutOverwriteAndReplacedWithIt() throws IOException {
        Path again = shared.resolve("again");
        assertThat(sparkSweep(sweepFile.toString(), again.toString(), "--partitions", "1").exitCode()).isZero();

        Result refused = sparkSweep(sweepFile.toString(), again.toString());
        assertThat(refused.exitCode()).isEqualTo(SparkSweep.EXIT_CANNOT_CREATE);
        assertThat(refused.err()).contains(again.resolve("runs.parquet").toString(), "--overwrite");

        Result replaced = sparkSweep(sweepFile.toString(), again.toString(), "--overwrite", "--partitions=2");
        assertThat(replaced.exitCode()).as(replaced.err()).isZero();
        assertThat(partFiles(again)).hasSize(2);
        assertThat(LocalSpark.session().read().parquet(again.resolve("runs.parquet").toString()).count()).isEqualTo(4);
    }

    @Test
    void aBadSweepFileIsRefusedWithItsPlaceAndNoStackTrace(@TempDir Path dir) throws IOException {
        Path good = WallTourSweep.in(dir);
        Path bad = Files.writeString(good.resolveSibling("bad.sweep.json"), """
                {"name": "bad",
                 "scenarios": ["wall-tour.json"],
                 "seeds": {"from": 1, "to": 2},
                 "axes": [{"network.los": [0, 0.3]}],
                 "goal": {"ended": "allDone"}}
                """);

        Result result = sparkSweep(bad.toString(), dir.resolve("out").toString());

        assertThat(result.exitCode()).isEqualTo(SparkSweep.EXIT_BAD_INPUT);
        assertThat(result.err()).startsWith("starl-spark: " + bad + ":").contains("unknown key 'los'");
        assertThat(result.err().substring(("starl-spark: " + bad).length())).matches("(?s):\\d+:\\d+: .*");
        assertThat(result.err()).doesNotContain("Exception", "\tat ");
        assertThat(dir.resolve("out")).doesNotExist();
    }

    @Test
    void aJobThatFailsSaysWhyInOneLine(@TempDir Path dir) throws IOException {
        Path notADirectory = Files.writeString(dir.resolve("out"), "a file where the output directory should be");

        Result result = sparkSweep(sweepFile.toString(), notADirectory.toString());

        assertThat(result.exitCode()).isEqualTo(SparkSweep.EXIT_JOB_FAILED);
        assertThat(result.err()).startsWith("starl-spark: the job failed: ").hasLineCount(1);
    }

    @Test
    void aMissingSweepFileIsNoInputNamingIt(@TempDir Path dir) {
        Path missing = dir.resolve("nowhere.sweep.json");

        Result result = sparkSweep(missing.toString(), dir.resolve("out").toString());

        assertThat(result.exitCode()).isEqualTo(SparkSweep.EXIT_NO_INPUT);
        assertThat(result.err()).isEqualTo("starl-spark: " + missing + ": no such file" + System.lineSeparator());
    }

    @Test
    void aCommandLineWithoutAnOutputDirectoryIsAUsageError() {
        Result result = sparkSweep(sweepFile.toString());

        assertThat(result.exitCode()).isEqualTo(SparkSweep.EXIT_USAGE);
        assertThat(result.err()).contains("no output directory given", "usage: spark-submit");
    }

    private static List<Object> compared(Sweep sweep, List<Object> values) {
        List<Object> kept = new ArrayList<>();
        for (int c = 0; c < values.size(); c++) {
            if (!NOT_COMPARED.contains(sweep.schema().columns().get(c).name())) {
                kept.add(values.get(c));
            }
        }
        return kept;
    }

    private static List<Path> partFiles(Path outDir) throws IOException {
        try (Stream<Path> files = Files.list(outDir.resolve("runs.parquet"))) {
            return files.filter(f -> f.getFileName().toString().startsWith("part-")).toList();
        }
    }

    private static Result sparkSweep(String... args) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        int code = SparkSweep.run(args, name -> LocalSpark.session(), new PrintStream(out, true, StandardCharsets.UTF_8),
                new PrintStream(err, true, StandardCharsets.UTF_8));
        return new Result(code, out.toString(StandardCharsets.UTF_8), err.toString(StandardCharsets.UTF_8));
    }
}
