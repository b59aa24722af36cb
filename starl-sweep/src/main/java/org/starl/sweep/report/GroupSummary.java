package org.starl.sweep.report;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;

/**
 * The statistics of one group of runs: one row of a table of the report.
 *
 * @param key                the group
 * @param runs               runs in the group
 * @param runsWithViolations runs with at least one violation
 * @param violations         violations in all
 * @param goal               runs that met the goal, with the rate's interval
 * @param times              the times to finish of the runs that reached allDone
 */
record GroupSummary(GroupKey key, int runs, int runsWithViolations, long violations, GoalRate goal,
        FinishTimes times) {
    /** The summary of {@code runs}, all of group {@code key}. */
    static GroupSummary of(GroupKey key, List<ReportRun> runs) {
        int withViolations = 0;
        long violations = 0;
        long met = 0;
        for (ReportRun run : runs) {
            if (run.violations() > 0) {
                withViolations++;
            }
            violations += run.violations();
            if (run.goalMet()) {
                met++;
            }
        }
        return new GroupSummary(key, runs.size(), withViolations, violations, GoalRate.of(met, runs.size()),
                FinishTimes.of(runs));
    }

    /** The runs that did not reach allDone. */
    int notFinished() {
        return runs - times.count();
    }

    /** One summary per app × team, in {@link GroupKey#ORDER}. */
    static List<GroupSummary> byAppAndTeam(List<ReportRun> runs) {
        return grouped(runs, -1);
    }

    /** One summary per app × team × value of parameter {@code index}, in {@link GroupKey#ORDER}. */
    static List<GroupSummary> byParameter(List<ReportRun> runs, int index) {
        return grouped(runs, index);
    }

    private static List<GroupSummary> grouped(List<ReportRun> runs, int index) {
        Map<GroupKey, List<ReportRun>> groups = new TreeMap<>(GroupKey.ORDER);
        for (ReportRun run : runs) {
            GroupKey key = new GroupKey(run.app(), run.team(), index < 0 ? null : run.parameters().get(index));
            groups.computeIfAbsent(key, k -> new ArrayList<>()).add(run);
        }
        List<GroupSummary> summaries = new ArrayList<>();
        groups.forEach((key, members) -> summaries.add(of(key, members)));
        return summaries;
    }
}
