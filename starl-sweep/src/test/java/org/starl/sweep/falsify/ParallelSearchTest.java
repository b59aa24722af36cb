package org.starl.sweep.falsify;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.locks.LockSupport;
import org.apache.commons.math3.exception.TooManyEvaluationsException;
import org.apache.commons.math3.optim.InitialGuess;
import org.apache.commons.math3.optim.MaxEval;
import org.apache.commons.math3.optim.SimpleBounds;
import org.apache.commons.math3.optim.nonlinear.scalar.GoalType;
import org.apache.commons.math3.optim.nonlinear.scalar.ObjectiveFunction;
import org.apache.commons.math3.optim.nonlinear.scalar.noderiv.CMAESOptimizer;
import org.apache.commons.math3.random.MersenneTwister;
import org.junit.jupiter.api.Test;

/**
 * The search itself, on objectives of plain functions (no simulation): every run has its number,
 * the runs are the same for any number of jobs and any timing, CMA-ES finds what random search
 * finds with fewer runs, a converged search restarts, and stopping at the first counterexample
 * keeps the runs up to it.
 */
class ParallelSearchTest {
    /** A bowl: its bottom, -1 at (0.8, 0.2, 0.7), the squared distance from it less 1 elsewhere. */
    private static double bowl(double[] x) {
        double[] bottom = {0.8, 0.2, 0.7};
        double sum = 0;
        for (int i = 0; i < x.length; i++) {
            sum += (x[i] - bottom[i]) * (x[i] - bottom[i]);
        }
        return sum - 1;
    }

    /** Each run's number, search and point, as the search made them; each run's thread waits a moment of its own. */
    private static Map<Integer, String> runs(Method method, int budget, int searches, long seed, boolean stopAtFirst,
                                             int jobs, java.util.function.ToDoubleFunction<double[]> f) throws Exception {
        Map<Integer, String> runs = new ConcurrentHashMap<>();
        int stopped = new ParallelSearch(method, 3, budget, searches, seed, stopAtFirst, jobs).run((run, s, unit) -> {
            // A different delay for every run and job count: the timing must not matter.
            LockSupport.parkNanos(((run * 7919L + jobs * 104729L) % 5) * 1_000_000L);
            double value = f.applyAsDouble(unit);
            String previous = runs.put(run, s + " " + java.util.Arrays.toString(unit) + " " + value);
            assertThat(previous).as("run %d made twice", run).isNull();
            return value;
        });
        Map<Integer, String> ordered = new TreeMap<>(runs);
        if (stopped >= 0) {
            ordered.keySet().removeIf(run -> run > stopped);
        }
        return ordered;
    }

    private static double value(String line) {
        return Double.parseDouble(line.substring(line.lastIndexOf(' ') + 1));
    }

    private static double best(Map<Integer, String> runs) {
        return runs.values().stream().mapToDouble(ParallelSearchTest::value).min().orElseThrow();
    }

    @Test
    void cmaesRunsAreNumberedBySearchAndTheSameForAnyJobs() throws Exception {
        Map<Integer, String> one = runs(Method.cmaes, 60, 4, 7, false, 1, ParallelSearchTest::bowl);
        Map<Integer, String> three = runs(Method.cmaes, 60, 4, 7, false, 3, ParallelSearchTest::bowl);
        assertThat(one.keySet()).containsExactlyElementsOf(range(60));
        assertThat(three).isEqualTo(one);
        for (Map.Entry<Integer, String> run : one.entrySet()) {
            // Search s's k-th run is run k * searches + s.
            assertThat(run.getValue()).startsWith((run.getKey() % 4) + " ");
        }
        // Search 0 starts at the box's centre.
        assertThat(one.get(0)).startsWith("0 [0.5, 0.5, 0.5] ");
        assertThat(runs(Method.cmaes, 60, 4, 8, false, 2, ParallelSearchTest::bowl)).isNotEqualTo(one);
    }

    @Test
    void aGenerationsPointsRunSideBySideAreThoseOfTheOptimizerValuingOneAtATime() throws Exception {
        int budget = 40;
        long seed = 7;
        // The optimiser itself, one value at a time, with the search's start, step, population and generator.
        List<String> alone = new ArrayList<>();
        CMAESOptimizer optimizer = new CMAESOptimizer(CmaesGenerations.MAX_GENERATIONS, 0, true, 0, 0,
                new MersenneTwister(new int[] {(int) seed, (int) (seed >>> 32), 0, 0, 0x434d4145}), false, null);
        try {
            optimizer.optimize(new MaxEval(budget), new ObjectiveFunction(x -> {
                double value = bowl(x);
                alone.add("0 " + java.util.Arrays.toString(x) + " " + value);
                return value;
            }), GoalType.MINIMIZE, new InitialGuess(new double[] {0.5, 0.5, 0.5}),
                    new SimpleBounds(new double[3], new double[] {1, 1, 1}),
                    new CMAESOptimizer.Sigma(new double[] {ParallelSearch.SIGMA, ParallelSearch.SIGMA, ParallelSearch.SIGMA}),
                    new CMAESOptimizer.PopulationSize(ParallelSearch.populationSize(3)));
        } catch (TooManyEvaluationsException e) {
            // The budget is met, mid-generation.
        }
        assertThat(alone).hasSize(budget);
        Map<Integer, String> sideBySide = runs(Method.cmaes, budget, 1, seed, false, 3, ParallelSearchTest::bowl);
        assertThat(sideBySide.values()).containsExactlyElementsOf(alone);
    }

    @Test
    void randomRunsAreTheSameForAnyJobsAndAnUnevenBudgetIsSpentWhole() throws Exception {
        Map<Integer, String> one = runs(Method.random, 37, 4, 7, false, 1, ParallelSearchTest::bowl);
        Map<Integer, String> three = runs(Method.random, 37, 4, 7, false, 3, ParallelSearchTest::bowl);
        assertThat(one.keySet()).containsExactlyElementsOf(range(37));
        assertThat(three).isEqualTo(one);
        Map<Integer, String> cmaes = runs(Method.cmaes, 37, 4, 7, false, 2, ParallelSearchTest::bowl);
        assertThat(cmaes.keySet()).containsExactlyElementsOf(range(37));
    }

    @Test
    void cmaesFindsTheBowlsBottomWhereRandomPointsOfTheSameBudgetDoNot() throws Exception {
        double cmaes = best(runs(Method.cmaes, 200, 2, 1, false, 2, ParallelSearchTest::bowl));
        double random = best(runs(Method.random, 200, 2, 1, false, 2, ParallelSearchTest::bowl));
        assertThat(cmaes).isLessThan(-0.999);
        assertThat(random).isGreaterThan(cmaes);
    }

    @Test
    void aSearchThatConvergesOnAFlatObjectiveRestartsUntilItsShareIsSpent() throws Exception {
        Map<Integer, String> runs = runs(Method.cmaes, 80, 1, 3, false, 2, x -> Double.POSITIVE_INFINITY);
        assertThat(runs.keySet()).containsExactlyElementsOf(range(80));
        // On a flat objective CMA-ES stops after a few generations (its values vary by less than its
        // tolerance): the 80 runs are the centre's search and the restarts' from uniform points.
        assertThat(runs.values().stream().filter(line -> line.startsWith("0 [0.5, 0.5, 0.5] ")).count()).isEqualTo(1);
    }

    @Test
    void stoppingAtTheFirstCounterexampleKeepsEveryRunUpToTheLowestNegativeOne() throws Exception {
        for (Method method : Method.values()) {
            // Negative only within 0.32 of the bottom: not at the centre, where search 0 starts.
            Map<Integer, String> all = runs(method, 60, 3, 5, false, 1, x -> bowl(x) + 0.9);
            int first = all.entrySet().stream().filter(run -> value(run.getValue()) < 0)
                    .mapToInt(Map.Entry::getKey).min().orElseThrow();
            assertThat(first).isGreaterThan(0);
            for (int jobs : new int[] {1, 3}) {
                Map<Integer, String> stopped = runs(method, 60, 3, 5, true, jobs, x -> bowl(x) + 0.9);
                assertThat(stopped.keySet()).as(method + " on %d jobs", jobs).containsExactlyElementsOf(range(first + 1));
                assertThat(stopped).isEqualTo(new TreeMap<>(all).headMap(first + 1));
            }
        }
    }

    private static List<Integer> range(int n) {
        List<Integer> list = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            list.add(i);
        }
        return list;
    }
}
