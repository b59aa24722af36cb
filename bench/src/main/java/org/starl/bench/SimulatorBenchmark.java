package org.starl.bench;

import java.lang.management.ManagementFactory;
import java.lang.management.MemoryPoolMXBean;
import java.lang.management.MemoryType;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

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
        Path dir = TimedScenario.folderWith("patrol.starl", "starl-bench-sim");
        // Warm the JIT on a small run first; its figures are thrown away.
        measure(dir, new Size(64, 30, null), TimedScenario.Threads.fixed(1), new ArrayList<>());
        int cores = Runtime.getRuntime().availableProcessors();
        List<Figure> figures = new ArrayList<>();
        for (Size size : SIZES) {
            measure(dir, size, TimedScenario.Threads.fixed(1), figures);
            if (cores > 1) {
                measure(dir, size, TimedScenario.Threads.fixed(cores), figures);
                measure(dir, size, TimedScenario.Threads.chosen(cores), figures);
            }
        }
        return figures;
    }

    private static void measure(Path dir, Size size, TimedScenario.Threads threads, List<Figure> figures) {
        int columns = (int) Math.ceil(Math.sqrt(size.robots()));
        double sideMm = columns * SPACING_MM + SPACING_MM;
        String json = String.format(Locale.ROOT, """
                {"name": "patrol-%d", "app": "patrol.starl", "seed": 1, "until": %s,
                 "world": {"min": [0, 0, 0], "max": [%s, %s, 3000]},
                 "robots": [{"platform": "irobot-create", "count": %d, "layout": "grid", "spacingMm": %s}],
                 "network": {"delayMs": 15, "jitterMs": 5, "rangeMm": %s}}""",
                size.robots(), size.simulatedS(), sideMm, sideMm, size.robots(), SPACING_MM,
                size.rangeMm() == null ? "null" : size.rangeMm());
        TimedScenario.Outcome run = TimedScenario.run(dir.resolve("patrol-" + size.robots() + ".json"), json,
                size.simulatedS(), threads, () -> {
                    System.gc();
                    resetPeaks();
                });
        String label = threads.label(size.robots() + " robots" + (size.rangeMm() == null ? "" : ", 10 m range"));
        figures.add(new Figure(label + ": speed", run.speed(), "x real time"));
        figures.add(new Figure(label + ": peak heap", peakHeapBytes() / 1e6, "MB"));
        figures.add(new Figure(label + ": legs done", run.callsDone(), "legs"));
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
