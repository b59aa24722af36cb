package org.starl.sweep.report;

import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import org.starl.sim.text.Counted;
import org.starl.sweep.Column;

/**
 * The text of {@code report.md}: the sweep in four numbers, a table per parameter column (or
 * one by app and team when nothing was swept), the figures, and notes on how each statistic is
 * computed. It is a function of the table alone (no time, no path), so the same table gives
 * the same text, byte for byte.
 */
final class ReportText {
    private ReportText() {
    }

    /**
     * The report of {@code runs}: {@code byParameter.get(i)} groups them by parameter
     * {@code parameters.get(i)}; {@code figures} are the names of the figures written into
     * {@value SweepReport#FIGURES}.
     */
    static String markdown(List<ReportRun> runs, List<Column> parameters, List<List<GroupSummary>> byParameter,
            List<GroupSummary> byAppAndTeam, Set<String> figures) {
        StringBuilder text = new StringBuilder("# Sweep report\n\n");
        text.append(overview(runs, parameters, byAppAndTeam.size())).append("\n\n");
        GroupSummary all = GroupSummary.of(new GroupKey(null, null, null), runs);
        long allDone = runs.stream().filter(r -> ReportRun.ALL_DONE.equals(r.ended())).count();
        text.append("- runs: ").append(count(runs.size())).append('\n');
        text.append("- goal met: ").append(count(all.goal().met())).append(" of ").append(count(all.runs()));
        if (all.runs() > 0) {
            text.append(" (").append(Numbers.fraction(all.goal().rate())).append("; 95% interval ")
                    .append(Numbers.interval(all.goal())).append(')');
        }
        text.append('\n');
        text.append("- violations: ").append(count(all.violations())).append(" in all, in ")
                .append(Counted.of(all.runsWithViolations(), "run")).append('\n');
        text.append("- ended by allDone: ").append(count(allDone)).append(" of ").append(count(runs.size()))
                .append('\n');
        if (runs.isEmpty()) {
            return text.append("\nThe table holds no runs, so there is nothing more to report.\n").toString();
        }
        if (parameters.isEmpty()) {
            text.append("\n## By app and team\n\n").append(table(null, byAppAndTeam).render());
        }
        for (int p = 0; p < parameters.size(); p++) {
            Column parameter = parameters.get(p);
            text.append("\n## By ").append(parameter.name()).append("\n\n")
                    .append(table(parameter, byParameter.get(p)).render());
            String figure = ReportFigures.goalRateFile(parameter);
            if (figures.contains(figure)) {
                text.append("\n![Goal rate against ").append(parameter.name()).append("](")
                        .append(SweepReport.FIGURES).append('/').append(figure).append(")\n");
            }
        }
        text.append("\n## Time to finish\n\n");
        if (figures.contains(ReportFigures.TIME_TO_FINISH)) {
            text.append("The times to allDone (`all_done_s`) of the runs that reached it, by app and team: the box"
                    + " spans the 25th to the 75th percentile, the line inside is the median, the whiskers reach the"
                    + " farthest times within 1.5 box lengths, and the dots are the times beyond.\n\n");
            text.append("![Time to finish by app and team](").append(SweepReport.FIGURES).append('/')
                    .append(ReportFigures.TIME_TO_FINISH).append(")\n");
        } else {
            text.append("No run reached allDone, so there are no times to finish.\n");
        }
        return text.append(NOTES).toString();
    }

    private static String overview(List<ReportRun> runs, List<Column> parameters, int appsAndTeams) {
        long apps = runs.stream().map(ReportRun::app).distinct().count();
        long teams = runs.stream().map(ReportRun::team).distinct().count();
        StringBuilder text = new StringBuilder(Counted.of(runs.size(), "run")).append(" of ")
                .append(Counted.of(apps, "app")).append(" on ").append(Counted.of(teams, "team")).append(" (")
                .append(Counted.of(appsAndTeams, "app × team group")).append(')');
        if (parameters.isEmpty()) {
            return text.append("; nothing swept but the seed.").toString();
        }
        List<String> swept = new ArrayList<>();
        for (Column parameter : parameters) {
            swept.add("`" + parameter.name() + "` (" + (ReportRun.numeric(parameter) ? "a number" : "a text") + ")");
        }
        return text.append("; swept: ").append(String.join(", ", swept)).append('.').toString();
    }

    /** The table of {@code groups}, with the column of {@code parameter} if it is not null. */
    static MarkdownTable table(Column parameter, List<GroupSummary> groups) {
        List<String> header = new ArrayList<>(List.of("app", "team"));
        List<Boolean> right = new ArrayList<>(List.of(false, false));
        if (parameter != null) {
            header.add(parameter.name());
            right.add(ReportRun.numeric(parameter));
        }
        header.addAll(List.of("runs", "runs with violations", "violations", "goal met", "rate", "95% interval",
                "median s", "p90 s", "not finished"));
        right.addAll(List.of(true, true, true, true, true, false, true, true, true));
        boolean[] alignRight = new boolean[right.size()];
        for (int i = 0; i < alignRight.length; i++) {
            alignRight[i] = right.get(i);
        }
        MarkdownTable table = new MarkdownTable(header, alignRight);
        for (GroupSummary group : groups) {
            List<String> row = new ArrayList<>(List.of(String.valueOf(group.key().app()),
                    String.valueOf(group.key().team())));
            if (parameter != null) {
                row.add(Numbers.value(group.key().value()));
            }
            row.addAll(List.of(count(group.runs()), count(group.runsWithViolations()), count(group.violations()),
                    group.goal().met() + "/" + group.goal().runs(), Numbers.fraction(group.goal().rate()),
                    Numbers.interval(group.goal()), Numbers.seconds(group.times().medianS()),
                    Numbers.seconds(group.times().p90S()), count(group.notFinished())));
            table.add(row);
        }
        return table;
    }

    private static String count(long n) {
        return Long.toString(n);
    }

    private static final String NOTES = """

            ## Notes

            - **goal met** k/n: k of the group's n runs met the sweep's goal (`goal_met` is true); **rate** is k/n.
            - **95% interval**: the Wilson score interval of the rate at 95% confidence. With p = k/n and
              z = 1.959964 (the 97.5th percentile of the standard normal distribution), its centre is
              (p + z²/2n) / (1 + z²/n) and its half-width z·√(p(1 − p)/n + z²/4n²) / (1 + z²/n). Unlike the
              normal approximation it stays inside [0, 1] and holds for few runs and for rates of 0 or 1.
            - **median s** and **p90 s**: the 50th and 90th percentiles of the time to finish (`all_done_s`, in
              seconds of virtual time) over the group's runs that reached allDone, by definition R-7 of Hyndman
              and Fan: of n sorted times, the p-th percentile lies at rank 1 + (n − 1)·p/100, interpolated
              linearly between the two times around it (what DuckDB's `quantile_cont` gives). n/a if no run of
              the group reached allDone.
            - **not finished**: the group's runs that did not reach allDone (no `all_done_s`).
            - **runs with violations**: runs in which the checker found at least one violation of D1, D2, F1, F2
              or A1; **violations**: how many it found in all.
            - Groups are listed by app, then team (by their characters), then the parameter's value (numbers
              in increasing order, texts by their characters); `null` stands for runs without a value.
            """;
}
