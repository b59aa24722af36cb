package org.starl.spark;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import org.apache.spark.sql.SparkSession;
import org.starl.runtime.time.WallClock;
import org.starl.sweep.KeepTraces;
import org.starl.sweep.LocalSweep;
import org.starl.sweep.RunExecutor;
import org.starl.sweep.Sweep;
import org.starl.sweep.SweepBundle;
import org.starl.sweep.SweepLoader;

/**
 * The overhead of Spark against the local sweep, on the workload of {@code starl bench sweep}:
 * the wall tour on an iRobot Create over 64 seeds, once by {@code starl sweep}'s engine on every
 * core, once as the Spark job in {@code local[*]} (one task per run, then one task per core).
 * A program of its own, not a test: Spark's own start is reported apart, and each timing is
 * after a warm-up of the same work, so the figures are of the runs and the job. Run it with
 * {@code mvn -q -pl starl-spark test-compile exec:exec} (after the reactor's install).
 */
public final class SparkSweepBenchmark {
    static final int RUNS = 64;
    private static final Path REPOSITORY = Path.of("..").toAbsolutePath().normalize();

    private SparkSweepBenchmark() {
    }

    public static void main(String[] args) throws Exception {
        Path dir = Files.createTempDirectory("starl-bench-spark");
        Path app = dir.resolve("apps/reach-avoid-tour/tour.starl");
        Files.createDirectories(app.getParent());
        Files.copy(REPOSITORY.resolve("apps/reach-avoid-tour/tour.starl"), app);
        Path examples = Files.createDirectories(dir.resolve("examples"));
        Files.copy(REPOSITORY.resolve("examples/wall-tour.json"), examples.resolve("wall-tour.json"));
        Path file = Files.writeString(examples.resolve("bench.sweep.json"), "{\"name\": \"bench\", \"scenarios\": "
                + "[\"wall-tour.json\"], \"seeds\": {\"from\": 1, \"to\": " + RUNS + "}, \"goal\": {\"ended\": \"allDone\", "
                + "\"noViolations\": [\"D1\", \"D2\", \"F1\", \"F2\", \"A1\"]}}");
        Sweep sweep = new SweepLoader().load(file);
        int cores = Runtime.getRuntime().availableProcessors();

        RunExecutor executor = new RunExecutor(sweep);
        new LocalSweep(sweep, executor, dir.resolve("warm-up"), cores, KeepTraces.none).run(LocalSweep.Listener.SILENT);
        long start = WallClock.monotonicNanos();
        new LocalSweep(sweep, executor, dir.resolve("local"), cores, KeepTraces.none).run(LocalSweep.Listener.SILENT);
        double localS = seconds(start);

        start = WallClock.monotonicNanos();
        SparkSession spark = SparkSession.builder().master("local[*]").appName("starl-spark benchmark")
                .config("spark.driver.bindAddress", "127.0.0.1").config("spark.driver.host", "127.0.0.1")
                .config("spark.ui.enabled", false).getOrCreate();
        double sparkStartS = seconds(start);
        try {
            SweepBundle bundle = SweepBundle.of(sweep);
            SweepJob job = new SweepJob(spark);
            job.run(sweep, bundle, dir.resolve("spark-warm-up").toString(), 0, false);
            start = WallClock.monotonicNanos();
            job.run(sweep, bundle, dir.resolve("spark-per-run").toString(), 0, false);
            double perRunS = seconds(start);
            start = WallClock.monotonicNanos();
            job.run(sweep, bundle, dir.resolve("spark-per-core").toString(), cores, false);
            double perCoreS = seconds(start);
            print("local sweep, --jobs " + cores + " (the cores)", localS, "s");
            print("Spark local[*]: start of the session", sparkStartS, "s");
            print("Spark local[*], one task per run", perRunS, "s");
            print("Spark local[*], one task per core", perCoreS, "s");
            print("overhead, one task per run", perRunS / localS, "x the local sweep");
            print("overhead, one task per core", perCoreS / localS, "x the local sweep");
        } finally {
            spark.stop();
        }
    }

    private static double seconds(long startNanos) {
        return (WallClock.monotonicNanos() - startNanos) / 1e9;
    }

    private static void print(String name, double value, String unit) {
        System.out.printf(Locale.ROOT, "  %-50s %10.3f %s%n", name, value, unit);
    }
}
