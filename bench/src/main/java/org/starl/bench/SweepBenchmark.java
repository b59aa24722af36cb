package org.starl.bench;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.starl.runtime.platform.Platforms;
import org.starl.runtime.time.WallClock;
import org.starl.sweep.KeepTraces;
import org.starl.sweep.LocalSweep;
import org.starl.sweep.RunExecutor;
import org.starl.sweep.Sweep;
import org.starl.sweep.SweepException;
import org.starl.sweep.SweepLoader;

/**
 * {@code starl sweep}'s parallel speed-up: the wall tour on an iRobot Create over 64 seeds, as
 * a sweep into a fresh directory, on one job and on one job per core, after ten warm-up sweeps,
 * alternated eleven times (the medians: a run takes milliseconds, so one sweep is noisy). The programs are compiled once, before the clock starts,
 * so the figures are of the runs and the table alone.
 */
public final class SweepBenchmark implements Benchmark {
    static final int RUNS = 64;
    static final int WARM_UPS = 10;
    static final int REPEATS = 11;
    private static final String APP = "tour.starl";

    @Override
    public String name() {
        return "sweep";
    }

    @Override
    public String description() {
        return "starl sweep: " + RUNS + " wall tours (Create, seeds 1-" + RUNS + ") on 1 job and on every core; speed-up";
    }

    @Override
    public List<Figure> run() {
        try {
            Path dir = Files.createTempDirectory("starl-bench-sweep");
            BundledApps.copy(APP, dir);
            Files.writeString(dir.resolve("wall-tour.json"),
                    WallTourScenario.json(Platforms.named("irobot-create"), APP));
            Sweep sweep = sweep(dir, RUNS);
            RunExecutor executor = new RunExecutor(sweep);
            int cores = Runtime.getRuntime().availableProcessors();
            // Warm-up: the JIT compiles the simulator before any measured sweep (a run takes
            // milliseconds, so a cold one would measure the compiler).
            for (int i = 0; i < WARM_UPS; i++) {
                time(sweep, executor, dir.resolve("warm-up-" + i), cores);
            }
            // Alternated, so that both see the same machine; the median of each.
            double[] one = new double[REPEATS];
            double[] all = new double[REPEATS];
            for (int i = 0; i < REPEATS; i++) {
                one[i] = time(sweep, executor, dir.resolve("one-job-" + i), 1);
                all[i] = time(sweep, executor, dir.resolve("all-cores-" + i), cores);
            }
            double oneS = median(one);
            double allS = median(all);
            List<Figure> figures = new ArrayList<>();
            figures.add(new Figure("--jobs 1 (median of " + REPEATS + ")", oneS, "s"));
            figures.add(new Figure("--jobs " + cores + " (the cores; median of " + REPEATS + ")", allS, "s"));
            figures.add(new Figure("runs per second on " + cores + " jobs", RUNS / allS, "runs/s"));
            figures.add(new Figure("speed-up", oneS / allS, "x"));
            figures.add(new Figure("speed-up per core (aim >= 0.9)", oneS / allS / cores, "x"));
            return figures;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        } catch (SweepException e) {
            throw new IllegalStateException(e.getMessage(), e);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted", e);
        }
    }

    private static double time(Sweep sweep, RunExecutor executor, Path out, int jobs)
            throws SweepException, InterruptedException {
        long start = WallClock.monotonicNanos();
        LocalSweep.Summary summary = new LocalSweep(sweep, executor, out, jobs, KeepTraces.none).run(LocalSweep.Listener.SILENT);
        double seconds = (WallClock.monotonicNanos() - start) / 1e9;
        if (summary.ran() != RUNS) {
            throw new IllegalStateException("the sweep ran " + summary.ran() + " of " + RUNS + " runs");
        }
        return seconds;
    }

    private static double median(double[] values) {
        double[] sorted = values.clone();
        java.util.Arrays.sort(sorted);
        return sorted.length % 2 == 1 ? sorted[sorted.length / 2]
                : (sorted[sorted.length / 2 - 1] + sorted[sorted.length / 2]) / 2;
    }

    private static Sweep sweep(Path dir, int seeds) throws IOException, SweepException {
        Path file = dir.resolve("sweep-" + seeds + ".json");
        Files.writeString(file, "{\"name\": \"bench\", \"scenarios\": [\"wall-tour.json\"], \"seeds\": {\"from\": 1, "
                + "\"to\": " + seeds + "}, \"goal\": {\"ended\": \"allDone\", \"noViolations\": [\"D1\", \"D2\", \"F1\", "
                + "\"F2\", \"A1\"]}}");
        return new SweepLoader().load(file);
    }

}
