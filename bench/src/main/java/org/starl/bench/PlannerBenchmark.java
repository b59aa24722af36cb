package org.starl.bench;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.starl.runtime.geom.BoxObstacle;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.geom.Workspace;
import org.starl.runtime.plan.PlanRequest;
import org.starl.runtime.plan.PlanResult;
import org.starl.runtime.plan.PlannerSettings;
import org.starl.runtime.plan.RrtPlanner;
import org.starl.runtime.platform.Platform;
import org.starl.runtime.platform.Platforms;
import org.starl.runtime.random.RandomSource;

/**
 * The RRT planner on the leg A -> B of the paper's first experiment (a 5000 x 3000 mm world,
 * a wall x 2300–2700, y 0–2000), with the iRobot Create's own tracker and plant model
 * simulated along every edge: 1,000 plans, each with its own seed.
 */
public final class PlannerBenchmark implements Benchmark {
    private static final int WARM_UP = 200;
    private static final int RUNS = 1_000;
    static final Workspace WORLD = new Workspace(ItemPosition.ORIGIN, new ItemPosition(5000, 3000, 3000), 2);
    static final Obstacles WALL = new Obstacles(List.of(
            new BoxObstacle(new ItemPosition(2300, 0, 0), new ItemPosition(2700, 2000, 3000))));
    static final ItemPosition A = ItemPosition.of(1000, 1000);
    static final ItemPosition B = ItemPosition.of(4000, 1000);

    @Override
    public String name() {
        return "planner";
    }

    @Override
    public String description() {
        return "RRT with the Create's tracker in the loop, wall leg A -> B, 1,000 runs";
    }

    @Override
    public List<Figure> run() {
        Platform create = Platforms.named("irobot-create");
        PlanRequest request = new PlanRequest(create, create.defaults(), WORLD, new Pose(A, 0), B, WALL,
                PlannerSettings.forPlatform(create));
        RrtPlanner planner = new RrtPlanner();
        for (int i = 0; i < WARM_UP; i++) {
            planner.plan(request, RandomSource.seeded(-1 - i), () -> false);
        }
        double[] millis = new double[RUNS];
        List<Double> lengths = new ArrayList<>();
        double nodes = 0;
        for (int i = 0; i < RUNS; i++) {
            Stopwatch stopwatch = Stopwatch.start();
            PlanResult result = planner.plan(request, RandomSource.seeded(i), () -> false);
            millis[i] = stopwatch.elapsedNanos() / 1e6;
            nodes += result.nodes();
            if (result instanceof PlanResult.Found found) {
                lengths.add(found.lengthMm());
            }
        }
        Arrays.sort(millis);
        double[] sortedLengths = lengths.stream().mapToDouble(Double::doubleValue).sorted().toArray();
        List<Figure> figures = new ArrayList<>();
        figures.add(new Figure("planning time, median", millis[RUNS / 2], "ms"));
        figures.add(new Figure("planning time, p90", millis[RUNS * 9 / 10], "ms"));
        figures.add(new Figure("planning time, max", millis[RUNS - 1], "ms"));
        figures.add(new Figure("success rate", (double) lengths.size() / RUNS, "fraction"));
        figures.add(new Figure("path length after shortcut, median",
                sortedLengths.length == 0 ? Double.NaN : sortedLengths[sortedLengths.length / 2], "mm"));
        figures.add(new Figure("tree nodes, mean", nodes / RUNS, "nodes"));
        return figures;
    }
}
