package org.starl.spark;

import java.io.IOException;
import java.io.PrintStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.function.Function;
import org.apache.spark.sql.SparkSession;
import org.starl.sweep.RunExecutor;
import org.starl.sweep.Sweep;
import org.starl.sweep.SweepBundle;
import org.starl.sweep.SweepException;
import org.starl.sweep.SweepLoader;

/**
 * A sweep on a Spark cluster: the main class of {@code starl-spark.jar} for {@code spark-submit}
 * (docs/sweeps.md, "On a cluster"). The driver loads and checks the sweep, compiles its programs once
 * to refuse a bad one before the cluster is asked for anything, then runs every run as a task
 * and writes one row per run to {@code OUT_DIR/runs.parquet}, the columns and types of the
 * local sweep's table.
 *
 * <p>Exit codes, as the {@code starl} command's: 0 written, 64 usage error, 65 a bad sweep (its
 * message names the file, line, column and key), 66 the sweep file (or a file it names) does
 * not exist or cannot be read,
 * 70 the job failed, 73 the output exists (without {@code --overwrite}) or cannot be checked.
 */
public final class SparkSweep {
    static final int EXIT_OK = 0;
    static final int EXIT_USAGE = 64;
    static final int EXIT_BAD_INPUT = 65;
    static final int EXIT_NO_INPUT = 66;
    static final int EXIT_JOB_FAILED = 70;
    static final int EXIT_CANNOT_CREATE = 73;

    private SparkSweep() {
    }

    /** {@code SWEEP.json OUT_DIR [--partitions N] [--overwrite]}; exits with the codes above. */
    public static void main(String[] args) {
        int code = run(args, name -> SparkSession.builder().appName(name).getOrCreate(), System.out, System.err);
        if (SparkSession.getDefaultSession().isDefined()) {
            SparkSession.getDefaultSession().get().stop();
        }
        // On success main just returns, as spark-submit expects of it (on YARN an exit from the
        // driver's main, even 0, can be taken for a failure).
        if (code != EXIT_OK) {
            System.exit(code);
        }
    }

    /**
     * Runs the sweep of {@code args} in the session {@code sessions} makes for an application
     * name, printing progress to {@code out} and errors to {@code err}; the session is left open.
     *
     * @return the exit code
     */
    static int run(String[] args, Function<String, SparkSession> sessions, PrintStream out, PrintStream err) {
        SparkSweepArguments arguments;
        try {
            arguments = SparkSweepArguments.parse(args);
        } catch (SparkSweepArguments.BadArguments e) {
            err.println("starl-spark: " + e.getMessage());
            err.println(SparkSweepArguments.USAGE);
            return EXIT_USAGE;
        }
        String unreadable = unreadable(arguments.sweepFile());
        if (unreadable != null) {
            err.println("starl-spark: " + arguments.sweepFile() + ": " + unreadable);
            return EXIT_NO_INPUT;
        }
        Sweep sweep;
        SweepBundle bundle;
        try {
            sweep = new SweepLoader().load(arguments.sweepFile());
            new RunExecutor(sweep);   // compiles every program: a bad one is refused here, not in a task
            bundle = SweepBundle.of(sweep);
        } catch (SweepException e) {
            err.println("starl-spark: " + e.getMessage());
            return EXIT_BAD_INPUT;
        } catch (UncheckedIOException e) {
            err.println("starl-spark: " + e.getMessage());
            return EXIT_NO_INPUT;
        }
        SparkSession spark = sessions.apply("starl sweep " + sweep.name());
        SweepJob job = new SweepJob(spark);
        String runsPath = SweepJob.runsPath(arguments.outDir());
        try {
            if (!arguments.overwrite() && job.exists(runsPath)) {
                err.println("starl-spark: " + runsPath + " exists; give --overwrite to replace it");
                return EXIT_CANNOT_CREATE;
            }
        } catch (IOException e) {
            err.println("starl-spark: cannot look at " + runsPath + ": " + e.getMessage());
            return EXIT_CANNOT_CREATE;
        }
        out.printf("sweep %s: %d runs, %d files -> %s%n", sweep.name(), sweep.runs().size(), bundle.files().size(),
                runsPath);
        try {
            long rows = job.run(sweep, bundle, runsPath, arguments.partitions(), arguments.overwrite());
            out.printf("sweep %s: %d rows written to %s%n", sweep.name(), rows, runsPath);
            return EXIT_OK;
        } catch (Exception e) {
            // Scala declares no exceptions, so Spark's checked SparkException comes through here too.
            // Spark has logged the failed tasks with their stack traces; this is the one line that says why.
            err.println("starl-spark: the job failed: " + rootMessage(e));
            return EXIT_JOB_FAILED;
        }
    }

    /** Why the sweep file cannot be read, as starl says it; null if it can. */
    private static String unreadable(Path file) {
        if (!Files.exists(file)) {
            return "no such file";
        }
        if (Files.isDirectory(file)) {
            return "a directory, not a file";
        }
        return Files.isReadable(file) ? null : "cannot be read (permission denied)";
    }

    private static String rootMessage(Throwable e) {
        Throwable root = e;
        while (root.getCause() != null && root.getCause() != root) {
            root = root.getCause();
        }
        return root == e ? String.valueOf(e.getMessage()) : e.getMessage() + " (" + root + ")";
    }
}
