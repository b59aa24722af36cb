package org.starl.sweep.report;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.sql.ResultSet;
import java.sql.Statement;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import javax.imageio.ImageIO;
import org.apache.commons.math3.stat.interval.ConfidenceInterval;
import org.apache.commons.math3.stat.interval.WilsonScoreInterval;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.starl.sim.plot.RobotColours;
import org.starl.sweep.ResultsSource;
import org.starl.sweep.SyntheticSweep;

/** The report of known tables: its numbers, its groups and their order, its figures, and that it is the same from every source. */
class SweepReportTest {
    private static final String APP = SyntheticSweep.APP;
    private static final String DRONE = SyntheticSweep.DRONE;
    private static final String CREATES = SyntheticSweep.CREATES;

    @TempDir
    Path dir;

    @Test
    void theHeaderCountsTheWholeSweep() throws Exception {
        String report = report(SyntheticSweep.known(), dir);
        assertThat(report).startsWith("# Sweep report\n\n28 runs of 1 app on 2 teams (2 app × team groups);"
                + " swept: `network_loss` (a number), `layout` (a text).\n");
        assertThat(report).contains("\n- runs: 28\n"
                + "- goal met: 14 of 28 (0.5000; 95% interval " + wilson(28, 14) + ")\n"
                + "- violations: 3 in all, in 2 runs\n"
                + "- ended by allDone: 19 of 28\n");
    }

    @Test
    void aTableByTheNumberParameterGivesEachGroupsRatesAndTimes() throws Exception {
        List<List<String>> rows = table(report(SyntheticSweep.known(), dir), "By network_loss");
        assertThat(wilson(10, 7)).isEqualTo("[0.3968, 0.8922]");
        // Drones before Creates (by the team's name), then the loss upwards; R-7 percentiles of the times listed in known().
        assertThat(rows).containsExactly(
                List.of(APP, DRONE, "0.0", "4", "0", "0", "4/4", "1.0000", wilson(4, 4), "6.50", "7.70", "0"),
                List.of(APP, DRONE, "0.2", "4", "0", "0", "0/4", "0.0000", wilson(4, 0), "9.50", "9.90", "2"),
                List.of(APP, CREATES, "0.0", "10", "2", "3", "7/10", "0.7000", "[0.3968, 0.8922]", "13.50", "16.30", "2"),
                List.of(APP, CREATES, "0.2", "10", "0", "0", "3/10", "0.3000", wilson(10, 3), "24.00", "27.20", "5"));
        assertThat(wilson(4, 0)).isEqualTo("[0.0000, 0.4899]");
    }

    @Test
    void aTableByTheTextParameterGroupsByItsValues() throws Exception {
        List<List<String>> rows = table(report(SyntheticSweep.known(), dir), "By layout");
        assertThat(rows).containsExactly(
                List.of(APP, DRONE, "grid", "8", "0", "0", "4/8", "0.5000", wilson(8, 4), "7.50", "9.50", "2"),
                List.of(APP, CREATES, "grid", "10", "2", "3", "7/10", "0.7000", "[0.3968, 0.8922]", "13.50", "16.30", "2"),
                List.of(APP, CREATES, "ring", "10", "0", "0", "3/10", "0.3000", wilson(10, 3), "24.00", "27.20", "5"));
    }

    @Test
    void theMediansAndP90sAreDuckDbsQuantileCont() throws Exception {
        String report = report(SyntheticSweep.known(), dir);
        List<List<String>> rows = table(report, "By network_loss");
        List<List<String>> fromDuckDb = new ArrayList<>();
        try (ResultsSource source = ResultsSource.open(dir);
                Statement statement = source.connection().createStatement();
                ResultSet result = statement.executeQuery("SELECT team, network_loss,"
                        + " quantile_cont(all_done_s, 0.5), quantile_cont(all_done_s, 0.9)"
                        + " FROM runs GROUP BY ALL ORDER BY team, network_loss")) {
            while (result.next()) {
                fromDuckDb.add(List.of(result.getString(1), Numbers.plain(result.getDouble(2)),
                        String.format(Locale.ROOT, "%.2f", result.getDouble(3)),
                        String.format(Locale.ROOT, "%.2f", result.getDouble(4))));
            }
        }
        assertThat(rows).extracting(r -> List.of(r.get(1), r.get(2), r.get(9), r.get(10))).isEqualTo(fromDuckDb);
    }

    @Test
    void writesTheFiguresItLinksAsPngs() throws Exception {
        SyntheticSweep.known().writeDatabase(dir);
        List<Path> written;
        try (ResultsSource source = ResultsSource.open(dir)) {
            written = SweepReport.write(source, dir);
        }
        Path figures = dir.resolve("figures");
        assertThat(written).containsExactly(dir.resolve("report.md"), figures.resolve("goal-rate-network_loss.png"),
                figures.resolve("goal-rate-layout.png"), figures.resolve("time-to-finish.png"));
        String report = Files.readString(dir.resolve("report.md"));
        assertThat(links(report)).containsExactly("figures/goal-rate-network_loss.png", "figures/goal-rate-layout.png",
                "figures/time-to-finish.png");
        for (Path figure : written.subList(1, written.size())) {
            byte[] bytes = Files.readAllBytes(figure);
            assertThat(Arrays.copyOf(bytes, 8)).as(figure.toString())
                    .isEqualTo(new byte[] {(byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'});
            BufferedImage image = ImageIO.read(figure.toFile());
            assertThat(image.getWidth()).isEqualTo(1000);
            assertThat(image.getHeight()).isEqualTo(600);
            // Both app × team groups are drawn, each in its colour: drones in the first, Creates in the second.
            assertThat(colours(image)).as(figure.toString())
                    .contains(RobotColours.of(0).getRGB() & 0xffffff, RobotColours.of(1).getRGB() & 0xffffff);
        }
    }

    @Test
    void aDirectoryOfPartFilesGivesTheSameReportByteForByte() throws Exception {
        Path local = Files.createDirectories(dir.resolve("local"));
        Path spark = Files.createDirectories(dir.resolve("spark"));
        String fromDatabase = report(SyntheticSweep.known(), local);
        SyntheticSweep.known().writeParquetParts(spark, 3);
        List<Path> written;
        try (ResultsSource source = ResultsSource.open(spark)) {
            assertThat(source.origin()).isEqualTo(spark.resolve("runs.parquet"));
            written = SweepReport.write(source, spark);
        }
        assertThat(Files.readString(spark.resolve("report.md"))).isEqualTo(fromDatabase);
        assertThat(written).hasSize(4).allSatisfy(f -> assertThat(f).isNotEmptyFile());
    }

    @Test
    void theReportIsTheSameTwiceAndInAnyLocale() throws Exception {
        String first = report(SyntheticSweep.known(), dir);
        Locale before = Locale.getDefault();
        String second;
        try {
            Locale.setDefault(Locale.GERMANY);
            try (ResultsSource source = ResultsSource.open(dir)) {
                SweepReport.write(source, dir);
            }
            second = Files.readString(dir.resolve("report.md"));
        } finally {
            Locale.setDefault(before);
        }
        assertThat(second).isEqualTo(first).contains("0.7000").doesNotContain("0,7000");
    }

    @Test
    void withoutParametersOneTableGroupsByAppAndTeam() throws Exception {
        SyntheticSweep sweep = new SyntheticSweep(List.of());
        sweep.add("tour.starl", CREATES, List.of(), 12.0, 0, true).add("tour.starl", CREATES, List.of(), null, 1, false);
        sweep.add("patrol.starl", DRONE, List.of(), 30.0, 0, true);
        String report = report(sweep, dir);
        assertThat(report).contains("nothing swept but the seed.").doesNotContain("goal-rate");
        assertThat(table(report, "By app and team")).containsExactly(
                List.of("patrol.starl", DRONE, "1", "0", "0", "1/1", "1.0000", wilson(1, 1), "30.00", "30.00", "0"),
                List.of("tour.starl", CREATES, "2", "1", "1", "1/2", "0.5000", wilson(2, 1), "12.00", "12.00", "1"));
        assertThat(links(report)).containsExactly("figures/time-to-finish.png");
    }

    @Test
    void runsWithoutAValueComeLastAndTextsAreEscaped() throws Exception {
        SyntheticSweep sweep = new SyntheticSweep(List.of(SyntheticSweep.NETWORK_LOSS, SyntheticSweep.LAYOUT));
        List<Object> none = Arrays.asList(null, null);
        sweep.add(APP, CREATES, none, 3.0, 0, true);
        sweep.add(APP, CREATES, List.of(0.1, "a|b"), 4.0, 0, false);
        sweep.add(APP, CREATES, List.of(1e-5, "a|b"), 5.0, 0, true);
        String report = report(sweep, dir);
        assertThat(table(report, "By network_loss")).extracting(r -> r.get(2), r -> r.get(6))
                .containsExactly(org.assertj.core.groups.Tuple.tuple("0.00001", "1/1"),
                        org.assertj.core.groups.Tuple.tuple("0.1", "0/1"),
                        org.assertj.core.groups.Tuple.tuple("null", "1/1"));
        assertThat(table(report, "By layout")).extracting(r -> r.get(2)).containsExactly("a\\|b", "null");
        assertThat(links(report)).contains("figures/goal-rate-network_loss.png", "figures/goal-rate-layout.png");
    }

    @Test
    void whenNoRunFinishesThereAreNoTimes() throws Exception {
        SyntheticSweep sweep = new SyntheticSweep(List.of(SyntheticSweep.NETWORK_LOSS));
        sweep.add(APP, CREATES, List.of(0.0), null, 0, false).add(APP, CREATES, List.of(0.5), null, 0, false);
        String report = report(sweep, dir);
        assertThat(table(report, "By network_loss")).extracting(r -> r.get(9), r -> r.get(10), r -> r.get(11))
                .containsOnly(org.assertj.core.groups.Tuple.tuple("n/a", "n/a", "1"));
        assertThat(report).contains("No run reached allDone, so there are no times to finish.")
                .contains("- ended by allDone: 0 of 2\n");
        assertThat(links(report)).containsExactly("figures/goal-rate-network_loss.png");
        assertThat(dir.resolve("figures/time-to-finish.png")).doesNotExist();
    }

    @Test
    void anEmptyTableGivesAReportWithoutGroups() throws Exception {
        List<Path> written;
        new SyntheticSweep(List.of(SyntheticSweep.NETWORK_LOSS)).writeDatabase(dir);
        try (ResultsSource source = ResultsSource.open(dir)) {
            written = SweepReport.write(source, dir);
        }
        String report = Files.readString(dir.resolve("report.md"));
        assertThat(written).containsExactly(dir.resolve("report.md"));
        assertThat(report).contains("- runs: 0\n- goal met: 0 of 0\n- violations: 0 in all, in 0 runs\n")
                .contains("The table holds no runs").doesNotContain("## By");
    }

    @Test
    void theWilsonIntervalOfNoRunsIsNotANumber() {
        GoalRate none = GoalRate.of(0, 0);
        assertThat(none.rate()).isNaN();
        assertThat(Numbers.interval(none)).isEqualTo("n/a");
        assertThat(Numbers.interval(GoalRate.of(10, 10))).isEqualTo(wilson(10, 10)).endsWith(", 1.0000]");
    }

    /** Writes {@code sweep} into {@code dir} as a database, reports it, and returns report.md. */
    static String report(SyntheticSweep sweep, Path dir) throws Exception {
        sweep.writeDatabase(dir);
        try (ResultsSource source = ResultsSource.open(dir)) {
            SweepReport.write(source, dir);
        }
        return Files.readString(dir.resolve("report.md"));
    }

    /** The 95% Wilson interval of {@code met} of {@code runs} by commons-math, as the report writes it. */
    static String wilson(int runs, int met) {
        ConfidenceInterval interval = new WilsonScoreInterval().createInterval(runs, met, 0.95);
        return String.format(Locale.ROOT, "[%.4f, %.4f]", Math.max(0, interval.getLowerBound()),
                Math.min(1, interval.getUpperBound()));
    }

    /** The cells of the body of the table under {@code ## heading}. */
    static List<List<String>> table(String report, String heading) {
        int at = report.indexOf("\n## " + heading + "\n\n");
        assertThat(at).as("section " + heading).isNotNegative();
        List<String> lines = report.substring(at).lines().skip(3).takeWhile(l -> l.startsWith("|")).toList();
        assertThat(lines.get(1)).as("the alignment row").matches("\\|( -+:? \\|)+");
        List<List<String>> rows = new ArrayList<>();
        for (String line : lines.subList(2, lines.size())) {
            String inner = line.substring(1, line.length() - 1);
            rows.add(Arrays.stream(inner.split("(?<!\\\\)\\|")).map(String::trim).toList());
        }
        return rows;
    }

    /** The targets of the report's images, in order. */
    static List<String> links(String report) {
        List<String> links = new ArrayList<>();
        Matcher image = Pattern.compile("!\\[[^]]*]\\(([^)]*)\\)").matcher(report);
        while (image.find()) {
            links.add(image.group(1));
        }
        return links;
    }

    private static Set<Integer> colours(BufferedImage image) {
        Set<Integer> colours = new HashSet<>();
        for (int y = 0; y < image.getHeight(); y++) {
            for (int x = 0; x < image.getWidth(); x++) {
                colours.add(image.getRGB(x, y) & 0xffffff);
            }
        }
        return colours;
    }
}
