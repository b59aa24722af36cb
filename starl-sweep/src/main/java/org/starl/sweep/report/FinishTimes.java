package org.starl.sweep.report;

import java.util.Arrays;
import java.util.List;
import org.apache.commons.math3.stat.descriptive.rank.Percentile;

/**
 * The times to finish ({@code all_done_s}) of the runs that reached allDone, sorted, and their
 * percentiles by definition R-7 of Hyndman and Fan: the p-th percentile of n sorted values lies
 * at rank 1 + (n - 1) p / 100, interpolated linearly between the two values around it. It is
 * what DuckDB's {@code quantile_cont}, NumPy and R give by default, so a query can check it.
 */
final class FinishTimes {
    private final double[] sortedS;

    private FinishTimes(double[] sortedS) {
        this.sortedS = sortedS;
    }

    /** The times of these runs that finished. */
    static FinishTimes of(List<ReportRun> runs) {
        double[] times = runs.stream().filter(ReportRun::finished).mapToDouble(ReportRun::allDoneS).toArray();
        Arrays.sort(times);
        return new FinishTimes(times);
    }

    /** How many runs finished. */
    int count() {
        return sortedS.length;
    }

    /** The {@code p}-th percentile (0 < p <= 100), s; NaN if no run finished. */
    double percentileS(double p) {
        if (sortedS.length == 0) {
            return Double.NaN;
        }
        return new Percentile().withEstimationType(Percentile.EstimationType.R_7).evaluate(sortedS, p);
    }

    double medianS() {
        return percentileS(50);
    }

    double p90S() {
        return percentileS(90);
    }

    /** The times, in increasing order. */
    double[] sortedS() {
        return sortedS.clone();
    }
}
