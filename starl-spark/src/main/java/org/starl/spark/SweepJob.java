package org.starl.spark;

import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import org.apache.hadoop.fs.FileSystem;
import org.apache.spark.api.java.JavaRDD;
import org.apache.spark.api.java.JavaSparkContext;
import org.apache.spark.broadcast.Broadcast;
import org.apache.spark.sql.Row;
import org.apache.spark.sql.SaveMode;
import org.apache.spark.sql.SparkSession;
import org.starl.sweep.ResultsTable;
import org.starl.sweep.RunSpec;
import org.starl.sweep.Sweep;
import org.starl.sweep.SweepBundle;

/**
 * The Spark job of a sweep: the bundle broadcast to the executors (as {@link BundleBytes}), one
 * task per group of run numbers, each run's row made on an executor, and the rows written as
 * Parquet with the sweep's columns ({@link SparkSchema}). Partition {@code i} holds a consecutive range of runs
 * and becomes the part file {@code part-0000i-...}.
 */
final class SweepJob {
    /** The table's directory of part files in the output directory: the name of the local sweep's Parquet copy. */
    static final String RUNS = ResultsTable.PARQUET;

    private final SparkSession spark;

    SweepJob(SparkSession spark) {
        this.spark = spark;
    }

    /** Where the table of an output directory goes: {@code OUT_DIR/runs.parquet}. */
    static String runsPath(String outDir) {
        return new org.apache.hadoop.fs.Path(outDir, RUNS).toString();
    }

    /** True if {@code path} (a local path or a URI of any file system Spark's Hadoop knows) exists. */
    boolean exists(String path) throws IOException {
        org.apache.hadoop.fs.Path hadoopPath = new org.apache.hadoop.fs.Path(path);
        FileSystem files = hadoopPath.getFileSystem(spark.sparkContext().hadoopConfiguration());
        return files.exists(hadoopPath);
    }

    /**
     * Runs every run of {@code sweep} on the cluster and writes their rows to {@code runsPath}.
     *
     * @param partitions the number of tasks, at most one per run; 0 for one task per run
     * @param overwrite  replace a table already there, rather than fail
     * @return the number of rows written
     */
    long run(Sweep sweep, SweepBundle bundle, String runsPath, int partitions, boolean overwrite) {
        JavaSparkContext context = JavaSparkContext.fromSparkContext(spark.sparkContext());
        Broadcast<byte[]> shared = context.broadcast(BundleBytes.of(bundle));
        try {
            List<Integer> runs = new ArrayList<>();
            for (RunSpec spec : sweep.runs()) {
                runs.add(spec.run());
            }
            int tasks = Math.max(1, partitions == 0 ? runs.size() : Math.min(partitions, runs.size()));
            JavaRDD<Row> rows = context.parallelize(runs, tasks).map(new RunTask(shared));
            spark.createDataFrame(rows, SparkSchema.of(sweep.schema()))
                    .write()
                    .mode(overwrite ? SaveMode.Overwrite : SaveMode.ErrorIfExists)
                    .parquet(runsPath);
            return runs.size();
        } finally {
            shared.destroy();
        }
    }
}
