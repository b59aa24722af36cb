package org.starl.sweep.report;

import java.awt.Color;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.starl.sweep.Column;
import org.starl.sweep.ResultsException;
import org.starl.sweep.ResultsSource;

/**
 * The report of a sweep: {@value #REPORT} (plain Markdown) and its PNG figures in
 * {@value #FIGURES}, linked from it by relative paths. The report says how many runs met the
 * goal, had violations and reached allDone; for each parameter column a table by app, team and
 * the parameter's value (the goal rate with its 95% Wilson interval, the median and 90th
 * percentile of the time to finish, the runs that did not finish), and the goal rate against
 * the parameter as a figure; and the times to finish by app and team as a box plot. Its notes
 * say how each number is computed. The same table gives the same {@value #REPORT}, byte for byte.
 */
public final class SweepReport {
    /** The report's file, in the directory it is written into. */
    public static final String REPORT = "report.md";
    /** The directory of the figures, beside the report. */
    public static final String FIGURES = "figures";

    private SweepReport() {
    }

    /**
     * Writes {@value #REPORT} and the figures of {@code source}'s runs into {@code dir} (usually
     * {@code source.dir()}), replacing those there; returns the files written, the report first.
     *
     * @throws ResultsException if the rows cannot be read
     * @throws IOException      if a file cannot be written
     */
    public static List<Path> write(ResultsSource source, Path dir) throws ResultsException, IOException {
        // Figures are drawn off-screen; this must be set before AWT first loads.
        if (System.getProperty("java.awt.headless") == null) {
            System.setProperty("java.awt.headless", "true");
        }
        List<ReportRun> runs = ReportRun.readAll(source);
        List<Column> parameters = source.parameterColumns();
        List<GroupSummary> byAppAndTeam = GroupSummary.byAppAndTeam(runs);
        List<List<GroupSummary>> byParameter = new ArrayList<>();
        for (int p = 0; p < parameters.size(); p++) {
            byParameter.add(GroupSummary.byParameter(runs, p));
        }
        Path figuresDir = dir.resolve(FIGURES);
        Files.createDirectories(figuresDir);
        Map<GroupKey, Color> colours = ReportFigures.colours(byAppAndTeam);
        Set<String> figures = new LinkedHashSet<>();
        for (int p = 0; p < parameters.size(); p++) {
            String name = ReportFigures.goalRateFile(parameters.get(p));
            if (ReportFigures.writeGoalRate(parameters.get(p), byParameter.get(p), colours, figuresDir.resolve(name))) {
                figures.add(name);
            }
        }
        if (ReportFigures.writeTimeToFinish(byAppAndTeam, colours, figuresDir.resolve(ReportFigures.TIME_TO_FINISH))) {
            figures.add(ReportFigures.TIME_TO_FINISH);
        }
        Path report = dir.resolve(REPORT);
        Files.writeString(report, ReportText.markdown(runs, parameters, byParameter, byAppAndTeam, figures),
                StandardCharsets.UTF_8);
        List<Path> written = new ArrayList<>();
        written.add(report);
        figures.forEach(name -> written.add(figuresDir.resolve(name)));
        return written;
    }
}
