package org.starl.sweep.report;

import org.apache.commons.math3.stat.interval.ConfidenceInterval;
import org.apache.commons.math3.stat.interval.WilsonScoreInterval;

/**
 * How many of some runs met the goal, and the 95% Wilson score interval of the rate: the
 * interval stays inside [0, 1] and is honest for few runs and for rates near 0 or 1, where the
 * normal approximation is not.
 *
 * @param met   runs that met the goal
 * @param runs  runs in all
 * @param lower the interval's lower end; NaN without runs
 * @param upper the interval's upper end; NaN without runs
 */
record GoalRate(long met, long runs, double lower, double upper) {
    /** The confidence level of every interval of the report. */
    static final double CONFIDENCE = 0.95;

    static GoalRate of(long met, long runs) {
        if (runs == 0) {
            return new GoalRate(0, 0, Double.NaN, Double.NaN);
        }
        if (runs > Integer.MAX_VALUE) {
            throw new IllegalArgumentException(runs + " runs: more than a Wilson interval of commons-math takes");
        }
        ConfidenceInterval interval = new WilsonScoreInterval().createInterval((int) runs, (int) met, CONFIDENCE);
        // The formula's ends can stray past 0 or 1 by a rounding error.
        return new GoalRate(met, runs, clamp(interval.getLowerBound()), clamp(interval.getUpperBound()));
    }

    private static double clamp(double bound) {
        return Math.max(0, Math.min(1, bound));
    }

    /** The fraction of runs that met the goal; NaN without runs. */
    double rate() {
        return runs == 0 ? Double.NaN : (double) met / runs;
    }
}
