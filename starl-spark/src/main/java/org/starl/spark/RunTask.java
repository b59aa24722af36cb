package org.starl.spark;

import org.apache.spark.api.java.function.Function;
import org.apache.spark.broadcast.Broadcast;
import org.apache.spark.sql.Row;

/**
 * What an executor does with a run's number: finds the sweep of the broadcast bundle (its
 * {@link BundleBytes}; unpacked once per JVM), runs that run and hands back its row. A run is
 * deterministic, so a task that Spark retries or runs twice (speculation) gives the same row
 * again, but for its wall time.
 */
final class RunTask implements Function<Integer, Row> {
    private static final long serialVersionUID = 1L;

    private final Broadcast<byte[]> bundle;

    RunTask(Broadcast<byte[]> bundle) {
        this.bundle = bundle;
    }

    @Override
    public Row call(Integer run) {
        return SparkSchema.rowOf(UnpackedSweeps.of(BundleBytes.read(bundle.value())).run(run));
    }
}
