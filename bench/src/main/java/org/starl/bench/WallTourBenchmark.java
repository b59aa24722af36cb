package org.starl.bench;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.OptionalDouble;
import org.starl.runtime.platform.Platform;
import org.starl.runtime.platform.Platforms;

/**
 * The paper's wall tour through the product path, for every platform on the class path: the
 * compiled {@code reach-avoid-tour} app in the simulator, with 2 mm sensor noise and, for
 * aircraft, wind and gusts (see {@link WallTourScenario}). Per platform and leg it reports the
 * time from {@code doReachAvoid} to {@code done} (simulated seconds, d_t included) as median,
 * min and max over seeds 1 to 20, the largest overshoot past the point, and how many tours
 * finished all four legs.
 */
public final class WallTourBenchmark implements Benchmark {
    static final int SEEDS = 20;

    private final List<Platform> platforms;
    private final int seeds;

    /** Every platform on the class path, seeds 1 to {@value #SEEDS}. */
    public WallTourBenchmark() {
        this(Platforms.all(), SEEDS);
    }

    /** {@code platforms}, seeds 1 to {@code seeds}. */
    WallTourBenchmark(List<Platform> platforms, int seeds) {
        this.platforms = platforms;
        this.seeds = seeds;
    }

    @Override
    public String name() {
        return "wall-tour";
    }

    @Override
    public String description() {
        return "wall tour in the simulator, tour.starl, every platform: call to done (simulated s) over "
                + seeds + " seeds, largest overshoot";
    }

    @Override
    public List<Figure> run() {
        Path dir;
        try {
            dir = Files.createTempDirectory("starl-bench-wall-tour");
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        WallTourRun tours = new WallTourRun(dir);
        List<Figure> figures = new ArrayList<>();
        for (Platform platform : platforms) {
            List<List<WallTourLegs.Leg>> runs = new ArrayList<>();
            for (long seed = 1; seed <= seeds; seed++) {
                runs.add(tours.legs(platform, seed));
            }
            figures.addAll(figures(platform.name(), runs));
        }
        return figures;
    }

    /** The figures of {@code platform}'s runs, leg by leg, then the tours finished and retries. */
    static List<Figure> figures(String platform, List<List<WallTourLegs.Leg>> runs) {
        List<Figure> figures = new ArrayList<>();
        int legs = WallTourScenario.NAMES.size();
        for (int leg = 0; leg < legs; leg++) {
            String label = platform + (leg == 0 ? "" : " " + WallTourScenario.NAMES.get(leg - 1)) + " → "
                    + WallTourScenario.NAMES.get(leg);
            List<Double> times = new ArrayList<>();
            double overshootMm = 0;
            for (List<WallTourLegs.Leg> run : runs) {
                WallTourLegs.Leg one = run.get(leg);
                one.timeS().ifPresent(times::add);
                overshootMm = Math.max(overshootMm, one.overshootMm());
            }
            times.sort(null);
            figures.add(new Figure(label + ": median", median(times), "s"));
            figures.add(new Figure(label + ": min", times.isEmpty() ? Double.NaN : times.get(0), "s"));
            figures.add(new Figure(label + ": max", times.isEmpty() ? Double.NaN : times.get(times.size() - 1), "s"));
            figures.add(new Figure(label + ": largest overshoot", overshootMm, "mm"));
        }
        long finished = runs.stream().filter(run -> run.stream().allMatch(WallTourLegs.Leg::done)).count();
        long retries = runs.stream().flatMap(List::stream).mapToLong(leg -> Math.max(0, leg.calls() - 1)).sum();
        figures.add(new Figure(platform + ": tours finished", finished, "of " + runs.size()));
        figures.add(new Figure(platform + ": retried legs", retries, "calls"));
        return figures;
    }

    /** The median of sorted {@code values}; NaN for none. */
    static double median(List<Double> values) {
        int n = values.size();
        if (n == 0) {
            return Double.NaN;
        }
        return n % 2 == 1 ? values.get(n / 2) : (values.get(n / 2 - 1) + values.get(n / 2)) / 2;
    }
}
