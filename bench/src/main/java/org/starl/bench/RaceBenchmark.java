package org.starl.bench;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.StringJoiner;

/**
 * The paper's way-point race (Figure 5) at scale: N iRobot Creates share one stream of
 * way-points and whoever reaches the current one first moves the group on. The arena is the
 * example's 6 m × 4 m with its box obstacle, scaled by √(N/4) so the floor holds N robots at
 * the example's density; the example's six way-points, scaled likewise, repeat four times so
 * the race lasts the run; starts are the scenario's {@code random} layout; radio 15 ± 5 ms with
 * 10 % loss and 2 mm position noise, as in the example. Reports simulated seconds per wall-clock
 * second for 60 s of virtual time at N = 4, 16, 64, 128 and 256, on one thread and on one thread
 * per core (the same run, byte for byte).
 */
public final class RaceBenchmark implements Benchmark {
    static final double VIRTUAL_S = 60;
    private static final double[][] WAYPOINTS_MM = {
            {1000, 1000}, {5000, 1000}, {5000, 3000}, {1000, 3000}, {3000, 500}, {3000, 3500}};
    private static final int LAPS = 4;

    private static final List<Integer> SIZES = sizes();

    private static List<Integer> sizes() {
        String only = System.getProperty("starl.bench.race.robots");
        List<Integer> all = List.of(4, 16, 64, 128, 256);
        return only == null ? all : all.stream().filter(n -> String.valueOf(n).equals(only)).toList();
    }

    @Override
    public String name() {
        return "race";
    }

    @Override
    public String description() {
        return "simulated s per wall s, the way-point race of N Creates, 60 s virtual";
    }

    @Override
    public List<Figure> run() {
        return run(1);
    }

    @Override
    public List<Figure> run(int rounds) {
        Path dir = TimedScenario.folderWith("waypoint-race.starl", "starl-bench-race");
        // Warm the JIT on a small run first; its figures are thrown away.
        race(dir, 16, 30, TimedScenario.Threads.fixed(1));
        List<Figure> figures = new ArrayList<>();
        for (int robots : SIZES) {
            for (TimedRounds.Way way : TimedRounds.run(rounds, TimedRounds.waysOnThisMachine(),
                    threads -> race(dir, robots, VIRTUAL_S, threads))) {
                String label = way.threads().label(robots + " robots");
                figures.add(new Figure(label + ": speed", way.medianSpeed(), "x real time"));
                figures.add(new Figure(label + ": way-points reached", way.first().callsDone(), "calls done"));
            }
        }
        return figures;
    }

    /** The race scenario of {@code robots} Creates, as JSON. */
    static String scenario(int robots, double untilS) {
        double scale = Math.max(1, Math.sqrt(robots / 4.0));
        StringJoiner waypoints = new StringJoiner(", ");
        for (int lap = 0; lap < LAPS; lap++) {
            for (double[] waypoint : WAYPOINTS_MM) {
                waypoints.add(String.format(Locale.ROOT, "[%s, %s, 0]", waypoint[0] * scale, waypoint[1] * scale));
            }
        }
        return String.format(Locale.ROOT, """
                {"name": "race-%d", "app": "waypoint-race.starl", "seed": 5, "until": %s,
                 "world": {"min": [0, 0, 0], "max": [%s, %s, 3000],
                   "obstacles": [{"type": "box", "min": [%s, %s, 0], "max": [%s, %s, 3000]}]},
                 "inputs": {"waypoints": [%s]},
                 "robots": [{"platform": "irobot-create", "count": %d, "layout": "random"}],
                 "network": {"delayMs": 15, "jitterMs": 5, "loss": 0.1},
                 "environment": {"positionNoiseMm": 2.0}}""",
                robots, untilS, 6000 * scale, 4000 * scale, 2800 * scale, 1000 * scale, 3200 * scale, 3000 * scale,
                waypoints, robots);
    }

    private static TimedScenario.Outcome race(Path dir, int robots, double untilS, TimedScenario.Threads threads) {
        return TimedScenario.run(dir.resolve("race-" + robots + ".json"), scenario(robots, untilS), untilS, threads);
    }
}
