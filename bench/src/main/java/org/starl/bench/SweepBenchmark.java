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
 * a sweep into a fresh directory, on one job and then on one job per core. The programs are
 * compiled once, before the clock starts, so the figures are of the runs and the table alone.
 */
public final class SweepBenchmark implements Benchmark {
    static final int RUNS = 64;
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
            // Warm-up: the JIT compiles the simulator before either measured sweep.
            Sweep warmUp = sweep(dir, 2 * cores);
            new LocalSweep(warmUp, dir.resolve("warm-up"), cores, KeepTraces.none).run(LocalSweep.Listener.SILENT);
            double oneS = time(sweep, executor, dir.resolve("one-job"), 1);
            double allS = time(sweep, executor, dir.resolve("all-cores"), cores);
            List<Figure> figures = new ArrayList<>();
            figures.add(new Figure("--jobs 1", oneS, "s"));
            figures.add(new Figure("--jobs " + cores + " (the cores)", allS, "s"));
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

    private static Sweep sweep(Path dir, int seeds) throws IOException, SweepException {
        Path file = dir.resolve("sweep-" + seeds + ".json");
        Files.writeString(file, "{\"name\": \"bench\", \"scenarios\": [\"wall-tour.json\"], \"seeds\": {\"from\": 1, "
                + "\"to\": " + seeds + "}, \"goal\": {\"ended\": \"allDone\", \"noViolations\": [\"D1\", \"D2\", \"F1\", "
                + "\"F2\", \"A1\"]}}");
        return new SweepLoader().load(file);
    }

}
