package org.starl.sweep.falsify;

/** What a search asks of a point of the unit box: the objective there, smaller being worse for the system. */
@FunctionalInterface
interface PointObjective {
    /**
     * The objective at {@code unit} (a point of [0, 1]^d, which the callee may keep), run number
     * {@code run} of the search, made by search {@code search}; NaN if the point could not be run.
     * Called from many threads at once.
     */
    double value(int run, int search, double[] unit);
}
