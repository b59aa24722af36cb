package org.starl.sweep.falsify;

import java.util.List;
import org.starl.sim.check.RobustnessReport;

/**
 * One run of a search: which point of the box it ran, and what its trace measured.
 *
 * @param run       its number, from 0, fixed by the method alone (not by the threads' timing)
 * @param search    the CMA-ES search that asked for it, from 0 (0 for every random run)
 * @param values    each parameter's value, in the order of the search's parameters
 * @param objective the minimum of the objective's robustness values; NaN if the point was refused
 * @param report    every robustness value of its trace; null if the point was refused
 * @param refused   null, or why the scenario loader refused this point (a start inside an obstacle)
 */
public record FalsifyRun(int run, int search, List<Double> values, double objective, RobustnessReport report,
                         String refused) {
    public FalsifyRun {
        values = List.copyOf(values);
    }

    /** True if the run is a counterexample: its objective is negative. */
    public boolean isCounterexample() {
        return objective < 0;
    }
}
