package org.starl.spark;

import java.nio.file.Path;

/**
 * The command line of {@link SparkSweep}: {@code SWEEP.json OUT_DIR [--partitions N] [--overwrite]}.
 *
 * @param sweepFile  the sweep file, on the driver's disk
 * @param outDir     the output directory: a path or a URI Spark can write to ({@code hdfs://}, {@code s3a://}, ...)
 * @param partitions the number of tasks; 0 for one per run
 * @param overwrite  replace {@code OUT_DIR/runs.parquet} if it exists
 */
record SparkSweepArguments(Path sweepFile, String outDir, int partitions, boolean overwrite) {
    static final String USAGE = """
            usage: spark-submit --class org.starl.spark.SparkSweep starl-spark.jar SWEEP.json OUT_DIR [--partitions N] [--overwrite]
              SWEEP.json      the sweep file (its scenarios and programs beside it, as it names them)
              OUT_DIR         where OUT_DIR/runs.parquet is written: a path, or a URI such as hdfs://... or s3a://...
              --partitions N  run the runs in N tasks (N part files); default: one task per run
              --overwrite     replace OUT_DIR/runs.parquet if it exists""";

    /** A command line that does not say what to run: its message says why. */
    static final class BadArguments extends Exception {
        private static final long serialVersionUID = 1L;

        BadArguments(String message) {
            super(message);
        }
    }

    /** Reads {@code args}, options anywhere among the two operands. */
    static SparkSweepArguments parse(String[] args) throws BadArguments {
        String sweep = null;
        String out = null;
        int partitions = 0;
        boolean overwrite = false;
        for (int i = 0; i < args.length; i++) {
            String arg = args[i];
            if (arg.equals("--overwrite")) {
                overwrite = true;
            } else if (arg.equals("--partitions") || arg.startsWith("--partitions=")) {
                String value;
                if (arg.equals("--partitions")) {
                    if (i + 1 == args.length) {
                        throw new BadArguments("--partitions needs a number");
                    }
                    value = args[++i];
                } else {
                    value = arg.substring("--partitions=".length());
                }
                partitions = positive(value);
            } else if (arg.startsWith("--")) {
                throw new BadArguments("unknown option " + arg);
            } else if (sweep == null) {
                sweep = arg;
            } else if (out == null) {
                out = arg;
            } else {
                throw new BadArguments("one sweep file and one output directory, not also " + arg);
            }
        }
        if (out == null) {
            throw new BadArguments(sweep == null ? "no sweep file and no output directory given" : "no output directory given");
        }
        return new SparkSweepArguments(Path.of(sweep), out, partitions, overwrite);
    }

    private static int positive(String value) throws BadArguments {
        try {
            int n = Integer.parseInt(value);
            if (n > 0) {
                return n;
            }
        } catch (NumberFormatException e) {
            // said below
        }
        throw new BadArguments("--partitions needs a whole number of at least 1, not '" + value + "'");
    }
}
