package org.starl.spark;

import org.apache.spark.api.java.function.Function;
import org.apache.spark.broadcast.Broadcast;
import org.apache.spark.sql.Row;
import org.starl.sweep.SweepBundle;

/**
 * What an executor does with a run's number: finds the sweep of the broadcast bundle (unpacked
 * once per JVM), runs that run and hands back its row. A run is deterministic, so a task that
 * Spark retries or runs twice (speculation) gives the same row again, but for its wall time.
 */
final class RunTask implements Function<Integer, Row> {
    private static final long serialVersionUID = 1L;

    private final Broadcast<SweepBundle> bundle;

    RunTask(Broadcast<SweepBundle> bundle) {
        this.bundle = bundle;
    }

    @Override
    public Row call(Integer run) {
        return SparkSchema.rowOf(UnpackedSweeps.of(bundle.value()).run(run));
    }
}
