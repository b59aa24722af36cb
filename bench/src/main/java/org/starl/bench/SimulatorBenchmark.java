package org.starl.bench;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.lang.management.ManagementFactory;
import java.lang.management.MemoryPoolMXBean;
import java.lang.management.MemoryType;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.starl.sim.apps.AppException;
import org.starl.sim.apps.AppLoader;
import org.starl.sim.apps.StarlSources;
import org.starl.sim.engine.Simulation;
import org.starl.sim.scenario.Scenario;
import org.starl.sim.scenario.ScenarioException;
import org.starl.sim.scenario.ScenarioLoader;

/**
 * The simulator's speed on the patrol workload: every robot drives around a 1 m square near
 * its start with {@code doReachAvoid} and writes a {@code sharedsw} lap counter each lap;
 * iRobot Creates on a grid 2.5 m apart, no trace. Reports simulated seconds per wall-clock
 * second and peak heap for 64, 1,000 and 10,000 robots (the last with a 10 m radio range), on
 * one thread and on one thread per core (the same run, byte for byte).
 */
public final class SimulatorBenchmark implements Benchmark {
    private static final double SPACING_MM = 2500;

    /** One measured size: robots, simulated seconds, optional radio range. */
    private record Size(int robots, double simulatedS, Double rangeMm) {
    }

    private static final List<Size> SIZES = sizes();

    private static List<Size> sizes() {
        String only = System.getProperty("starl.bench.sim.robots");
        List<Size> all = List.of(new Size(64, 60, null), new Size(100, 30, null), new Size(1000, 20, null),
                new Size(10_000, 5, 10_000.0));
        return only == null ? all : all.stream().filter(s -> String.valueOf(s.robots()).equals(only)).toList();
    }

    @Override
    public String name() {
        return "sim";
    }

    @Override
    public String description() {
        return "simulated s per wall s and peak heap, patrol workload, Creates on a 2.5 m grid";
    }

    @Override
    public List<Figure> run() {
        Path dir;
        try {
            dir = Files.createTempDirectory("starl-bench-sim");
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        BundledApps.copy("patrol.starl", dir);
        // Warm the JIT on a small run first; its figures are thrown away.
        measure(dir, new Size(64, 30, null), 1, new ArrayList<>());
        int cores = Runtime.getRuntime().availableProcessors();
        List<Figure> figures = new ArrayList<>();
        for (Size size : SIZES) {
            measure(dir, size, 1, figures);
            if (cores > 1) {
                measure(dir, size, cores, figures);
            }
        }
        return figures;
    }

    private static void measure(Path dir, Size size, int threads, List<Figure> figures) {
        int columns = (int) Math.ceil(Math.sqrt(size.robots()));
        double sideMm = columns * SPACING_MM + SPACING_MM;
        String json = String.format(Locale.ROOT, """
                {"name": "patrol-%d", "app": "patrol.starl", "seed": 1, "until": %s,
                 "world": {"min": [0, 0, 0], "max": [%s, %s, 3000]},
                 "robots": [{"platform": "irobot-create", "count": %d, "layout": "grid", "spacingMm": %s}],
                 "network": {"delayMs": 15, "jitterMs": 5, "rangeMm": %s}}""",
                size.robots(), size.simulatedS(), sideMm, sideMm, size.robots(), SPACING_MM,
                size.rangeMm() == null ? "null" : size.rangeMm());
        try {
            Path file = dir.resolve("patrol-" + size.robots() + ".json");
            Files.writeString(file, json);
            Scenario scenario = new ScenarioLoader().load(file);
            AppLoader apps = new AppLoader(new StarlSources());
            apps.load(scenario.robots().get(0).app());
            System.gc();
            resetPeaks();
            // Only the run is timed: setting up 10,000 robots takes a while and is not simulation.
            Simulation simulation = new Simulation(scenario, apps.loaded(), 1, size.simulatedS(), null, null);
            simulation.useThreads(threads);
            Stopwatch stopwatch = Stopwatch.start();
            Simulation.Result result = simulation.run();
            double wallS = stopwatch.elapsedSeconds();
            long laps = result.robots().stream().mapToLong(robot -> robot.done()).sum();
            String label = size.robots() + " robots" + (size.rangeMm() == null ? "" : ", 10 m range") + ", " + threads
                    + (threads == 1 ? " thread" : " threads");
            figures.add(new Figure(label + ": speed", result.endS() / wallS, "x real time"));
            figures.add(new Figure(label + ": peak heap", peakHeapBytes() / 1e6, "MB"));
            figures.add(new Figure(label + ": legs done", laps, "legs"));
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        } catch (ScenarioException | AppException e) {
            throw new IllegalStateException(e.getMessage(), e);
        }
    }

    private static void resetPeaks() {
        for (MemoryPoolMXBean pool : ManagementFactory.getMemoryPoolMXBeans()) {
            if (pool.getType() == MemoryType.HEAP) {
                pool.resetPeakUsage();
            }
        }
    }

    private static long peakHeapBytes() {
        long peak = 0;
        for (MemoryPoolMXBean pool : ManagementFactory.getMemoryPoolMXBeans()) {
            if (pool.getType() == MemoryType.HEAP) {
                peak += pool.getPeakUsage().getUsed();
            }
        }
        return peak;
    }
}
