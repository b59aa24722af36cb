package org.starl.spark;

import org.starl.sweep.RunExecutor;
import org.starl.sweep.RunRow;
import org.starl.sweep.RunSpec;
import org.starl.sweep.Sweep;

/**
 * A sweep loaded on an executor, its programs compiled: what turns a run's number into its row.
 *
 * @param sweep    the sweep, loaded from its unpacked bundle
 * @param executor the executor of its runs (thread-safe: one per JVM serves every task)
 */
record LoadedSweep(Sweep sweep, RunExecutor executor) {
    /** Runs the run numbered {@code run} and measures it; its trace is not kept. */
    RunRow run(int run) {
        if (run < 0 || run >= sweep.runs().size()) {
            throw new IllegalArgumentException("sweep " + sweep.name() + " has runs 0 to " + (sweep.runs().size() - 1)
                    + ", not " + run);
        }
        RunSpec spec = sweep.runs().get(run);
        if (spec.run() != run) {
            throw new IllegalStateException("the sweep's run at " + run + " is numbered " + spec.run());
        }
        return executor.run(spec, null);
    }
}
