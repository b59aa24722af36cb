package org.starl.bench;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.starl.runtime.platform.Platform;
import org.starl.runtime.platform.Platforms;
import org.starl.sim.apps.AppException;
import org.starl.sim.apps.AppLoader;
import org.starl.sim.apps.StarlSources;
import org.starl.sim.engine.RobotState;
import org.starl.sim.engine.Simulation;
import org.starl.sim.scenario.Scenario;
import org.starl.sim.scenario.ScenarioException;
import org.starl.sim.scenario.ScenarioLoader;

/**
 * Antipodal swaps of 8, 16 and 32 robots of every platform on the class path
 * ({@link SwapScenario}): how long until every robot is {@code done} at the point opposite its
 * start, as a ratio to the same legs driven straight and unobstructed (robots passing through
 * each other, avoidance off), the smallest gap between two bodies in the swap (the
 * simulator's own measure: true positions after contact, every physics step), and how many robots arrived and how many calls were given up.
 */
public final class SwapBenchmark implements Benchmark {
    private static final int[] SIZES = {8, 16, 32};

    @Override
    public String name() {
        return "swap";
    }

    @Override
    public String description() {
        return "antipodal swaps of 8, 16, 32 robots, every platform: time to all arrived over straight legs, "
                + "smallest gap";
    }

    @Override
    public List<Figure> run() {
        Path dir;
        try {
            dir = Files.createTempDirectory("starl-bench-swap");
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        Path app = BundledApps.copy("swap.starl", dir);
        List<Figure> figures = new ArrayList<>();
        for (Platform platform : Platforms.all()) {
            for (int n : SIZES) {
                Swap straight = swap(dir, app, platform, n, false);
                Swap swap = swap(dir, app, platform, n, true);
                String label = platform.name() + " × " + n;
                figures.add(new Figure(label + ": all arrived", swap.lastArrivalS(), "s"));
                figures.add(new Figure(label + ": straight legs", straight.lastArrivalS(), "s"));
                figures.add(new Figure(label + ": ratio", swap.lastArrivalS() / straight.lastArrivalS(), "×"));
                figures.add(new Figure(label + ": smallest gap", swap.smallestGapMm(), "mm"));
                figures.add(new Figure(label + ": arrived", swap.arrived(), "of " + n));
                figures.add(new Figure(label + ": given up", swap.gaveUp(), "calls"));
            }
        }
        return figures;
    }

    /** What one swap did. */
    private record Swap(double lastArrivalS, double smallestGapMm, int arrived, long gaveUp) {
    }

    private static Swap swap(Path dir, Path app, Platform platform, int n, boolean others) {
        try {
            Path file = dir.resolve("swap-" + platform.name() + "-" + n + (others ? "" : "-straight") + ".json");
            Files.writeString(file, SwapScenario.json(platform, n, app.getFileName().toString(), others));
            Scenario scenario = new ScenarioLoader().load(file);
            AppLoader apps = new AppLoader(new StarlSources());
            apps.load(scenario.robots().get(0).app());
            double[] arrivedAtS = new double[n];
            Arrays.fill(arrivedAtS, Double.NaN);
            Simulation simulation = new Simulation(scenario, apps.loaded(), 1, SwapScenario.UNTIL_S, null, run -> {
                for (int i = 0; i < n; i++) {
                    RobotState robot = run.robotState(i);
                    if (Double.isNaN(arrivedAtS[i]) && robot.flags().done()) {
                        arrivedAtS[i] = run.nowS();
                    }
                }
            });
            Simulation.Result result = simulation.run();
            int arrived = (int) Arrays.stream(arrivedAtS).filter(t -> !Double.isNaN(t)).count();
            double last = arrived == n ? Arrays.stream(arrivedAtS).max().orElse(Double.NaN) : Double.NaN;
            long gaveUp = result.robots().stream().mapToLong(robot -> robot.gaveUp()).sum();
            return new Swap(last, result.closestRobots().gapMm(), arrived, gaveUp);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        } catch (ScenarioException | AppException e) {
            throw new IllegalStateException(e.getMessage(), e);
        }
    }
}
