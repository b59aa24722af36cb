package org.starl.bench;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.apache.commons.math3.stat.descriptive.rank.Median;
import org.starl.sweep.falsify.Falsifier;
import org.starl.sweep.falsify.Method;
import org.starl.sweep.falsify.Search;
import org.starl.sweep.falsify.SearchException;

/**
 * How fast the falsifier finds each {@link PlantedWeakness}: {@value #SEARCHES} searches (seeds 1
 * to {@value #SEARCHES}) by CMA-ES and as many at random, each stopped at its first
 * counterexample, on every core. Reports per weakness and method the median number of runs to the
 * first counterexample (a search that found none within its budget counts as one run past it),
 * how many searches found one, and the wall time; then random's median over CMA-ES's.
 */
public final class FalsifyBenchmark implements Benchmark {
    static final int SEARCHES = 10;

    @Override
    public String name() {
        return "falsify";
    }

    @Override
    public String description() {
        return "runs to the first counterexample of each planted weakness, CMA-ES against random search";
    }

    @Override
    public List<Figure> run() {
        int jobs = Runtime.getRuntime().availableProcessors();
        List<Figure> figures = new ArrayList<>();
        Path dir = temporaryFolder();
        // -Dstarl.bench.falsify.weakness=NAME measures that one alone.
        String only = System.getProperty("starl.bench.falsify.weakness");
        for (PlantedWeakness weakness : PlantedWeakness.ALL) {
            if (only != null && !only.equals(weakness.name())) {
                continue;
            }
            Search search = weakness.load(dir);
            double[] medians = new double[Method.values().length];
            for (Method method : Method.values()) {
                Searches outcome = searches(weakness, search.withMethod(method), jobs);
                String label = weakness.name() + ", " + label(method);
                medians[method.ordinal()] = outcome.medianRuns();
                figures.add(new Figure(label + ": median runs to the first counterexample", outcome.medianRuns(), "runs"));
                figures.add(new Figure(label + ": searches that found one", outcome.found(), "of " + SEARCHES));
                figures.add(new Figure(label + ": wall time", outcome.wallS(), "s"));
            }
            figures.add(new Figure(weakness.name() + ": random's median over CMA-ES's",
                    medians[Method.random.ordinal()] / medians[Method.cmaes.ordinal()], "x"));
        }
        return figures;
    }

    /** What {@value #SEARCHES} searches of one method found. */
    record Searches(double medianRuns, int found, double wallS) {
    }

    /** The {@value #SEARCHES} searches of {@code search}, with seeds 1 to {@value #SEARCHES}. */
    static Searches searches(PlantedWeakness weakness, Search search, int jobs) {
        double[] runs = new double[SEARCHES];
        int found = 0;
        double wallS = 0;
        for (int seed = 1; seed <= SEARCHES; seed++) {
            Falsifier.Result result = falsify(weakness, search.withSeed(seed).withStopAtFirst(true), jobs);
            found += result.foundCounterexample() ? 1 : 0;
            runs[seed - 1] = result.foundCounterexample() ? result.firstCounterexample() + 1 : search.budget() + 1;
            wallS += result.wallS();
        }
        return new Searches(new Median().evaluate(runs), found, wallS);
    }

    /** One search of {@code weakness}. */
    static Falsifier.Result falsify(PlantedWeakness weakness, Search search, int jobs) {
        try {
            return new Falsifier(search, weakness.controllers()).run(jobs, Falsifier.Listener.SILENT);
        } catch (SearchException e) {
            throw new IllegalStateException(weakness.name() + ": " + e.getMessage(), e);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException(weakness.name() + ": interrupted", e);
        }
    }

    private static String label(Method method) {
        return method == Method.cmaes ? "CMA-ES" : "random";
    }

    private static Path temporaryFolder() {
        try {
            return Files.createTempDirectory("starl-bench-falsify");
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
