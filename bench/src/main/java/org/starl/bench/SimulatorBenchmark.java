package org.starl.bench;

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
        return run(1);
    }

    @Override
    public List<Figure> run(int rounds) {
        Path dir = TimedScenario.folderWith("patrol.starl", "starl-bench-sim");
        // Warm the JIT on a small run first; its figures are thrown away.
        patrol(dir, new Size(64, 30, null), TimedScenario.Threads.fixed(1));
        List<Figure> figures = new ArrayList<>();
        for (Size size : SIZES) {
            for (TimedRounds.Way way : TimedRounds.run(rounds, TimedRounds.waysOnThisMachine(),
                    threads -> patrol(dir, size, threads))) {
                String label = way.threads().label(size.robots() + " robots"
                        + (size.rangeMm() == null ? "" : ", 10 m range"));
                figures.add(new Figure(label + ": speed", way.medianSpeed(), "x real time"));
                figures.add(new Figure(label + ": peak heap", way.largestPeakHeapMb(), "MB"));
                figures.add(new Figure(label + ": legs done", way.first().callsDone(), "legs"));
            }
        }
        return figures;
    }

    private static TimedScenario.Outcome patrol(Path dir, Size size, TimedScenario.Threads threads) {
        int columns = (int) Math.ceil(Math.sqrt(size.robots()));
        double sideMm = columns * SPACING_MM + SPACING_MM;
        String json = String.format(Locale.ROOT, """
                {"name": "patrol-%d", "app": "patrol.starl", "seed": 1, "until": %s,
                 "world": {"min": [0, 0, 0], "max": [%s, %s, 3000]},
                 "robots": [{"platform": "irobot-create", "count": %d, "layout": "grid", "spacingMm": %s}],
                 "network": {"delayMs": 15, "jitterMs": 5, "rangeMm": %s}}""",
                size.robots(), size.simulatedS(), sideMm, sideMm, size.robots(), SPACING_MM,
                size.rangeMm() == null ? "null" : size.rangeMm());
        return TimedScenario.run(dir.resolve("patrol-" + size.robots() + ".json"), json, size.simulatedS(), threads);
    }

}
