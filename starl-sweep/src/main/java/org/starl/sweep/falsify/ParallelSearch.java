package org.starl.sweep.falsify;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.ThreadFactory;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicReference;
import org.apache.commons.math3.random.MersenneTwister;

/**
 * The search over the unit box [0, 1]^d, on {@code jobs} threads, deterministic whatever the
 * threads' timing: every run has a number fixed by the method alone, and what a run is given
 * depends only on the runs before it in its own search.
 *
 * <p>CMA-ES: {@code searches} independent CMA-ES searches (Apache Commons Math's
 * {@code CMAESOptimizer}) side by side, each on its share of the budget and each running the
 * points of a generation side by side ({@link CmaesGenerations}); search 0 starts at the box's
 * centre, the others at uniform points, and a search that converges before its share is spent
 * starts again at a new uniform point. Search {@code s}'s {@code k}-th run is run
 * {@code k × searches + s}. Random: run {@code n} is the {@code n}-th uniform point of the seed,
 * the runs in parallel.
 *
 * <p>Stopping at the first counterexample: once run {@code n} has a negative objective, no run
 * numbered above {@code n} starts; runs below it still run, and may find a lower one. The runs
 * that count are then those numbered up to the lowest negative run, whatever the timing.
 */
final class ParallelSearch {
    /** The initial step of every CMA-ES search, in the unit box (a third of it, nearly). */
    static final double SIGMA = 0.3;
    /** What the optimizer is given for an objective of +Infinity (vacuous) or NaN (a point not run). */
    static final double OPTIMIZER_CAP = 1e15;

    private final Method method;
    private final int dimensions;
    private final int budget;
    private final int searches;
    private final long seed;
    private final boolean stopAtFirst;
    private final int jobs;
    private final AtomicInteger firstNegative = new AtomicInteger(Integer.MAX_VALUE);
    private final AtomicReference<Throwable> failure = new AtomicReference<>();
    private volatile boolean cancelled;

    ParallelSearch(Method method, int dimensions, int budget, int searches, long seed, boolean stopAtFirst, int jobs) {
        if (jobs < 1) {
            throw new IllegalArgumentException("jobs must be at least 1, not " + jobs);
        }
        this.method = method;
        this.dimensions = dimensions;
        this.budget = budget;
        this.searches = searches;
        this.seed = seed;
        this.stopAtFirst = stopAtFirst;
        this.jobs = jobs;
    }

    /** The CMA-ES population of a box of {@code d} dimensions: 4 + ⌊3 ln d⌋, CMA-ES's own default. */
    static int populationSize(int d) {
        return 4 + (int) Math.floor(3 * Math.log(d));
    }

    /** Search {@code s}'s share of the budget: an even split, the first searches one run more where it does not divide. */
    int share(int s) {
        return budget / searches + (s < budget % searches ? 1 : 0);
    }

    /**
     * Runs the search. Returns the number of the lowest-numbered run with a negative objective if
     * the search stopped at it ({@code stopAtFirst}), else -1; every run below it (or every run
     * of the budget) has been given to {@code objective} by then.
     *
     * @throws RuntimeException what {@code objective} threw, after the other runs under way end
     */
    int run(PointObjective objective) throws InterruptedException {
        // Random search: one thread per job, each taking the next run. CMA-ES: a thread per search
        // that asks for its generations, and the jobs' threads that run their points.
        int threads = method == Method.random ? Math.min(jobs, budget) : Math.min(searches, budget);
        ExecutorService pool = Executors.newFixedThreadPool(Math.max(1, threads), daemons("starl-falsify-"));
        ExecutorService runs = method == Method.random ? null
                : Executors.newFixedThreadPool(jobs, daemons("starl-falsify-run-"));
        try {
            List<Future<?>> tasks = new ArrayList<>();
            if (method == Method.random) {
                AtomicInteger next = new AtomicInteger();
                for (int t = 0; t < threads; t++) {
                    tasks.add(pool.submit(() -> randomWorker(next, objective)));
                }
            } else {
                for (int s = 0; s < threads; s++) {
                    int search = s;
                    tasks.add(pool.submit(() -> cmaes(search, runs, objective)));
                }
            }
            for (Future<?> task : tasks) {
                try {
                    task.get();
                } catch (ExecutionException e) {
                    failure.compareAndSet(null, e.getCause());
                    cancelled = true;
                }
            }
        } finally {
            pool.shutdownNow();
            if (runs != null) {
                runs.shutdownNow();
            }
        }
        Throwable failed = failure.get();
        if (failed instanceof RuntimeException runtime) {
            throw runtime;
        }
        if (failed instanceof Error error) {
            throw error;
        }
        if (failed != null) {
            throw new IllegalStateException(failed);
        }
        return stopAtFirst && firstNegative.get() != Integer.MAX_VALUE ? firstNegative.get() : -1;
    }

    /** Stops the search: no run starts after this; the runs under way end. */
    void cancel() {
        cancelled = true;
    }

    boolean cancelled() {
        return cancelled;
    }

    /** Whether run {@code n} may start. */
    private boolean admitted(int n) {
        return !cancelled && failure.get() == null && !(stopAtFirst && n > firstNegative.get());
    }

    private double evaluate(PointObjective objective, int run, int search, double[] unit) {
        double value;
        try {
            value = objective.value(run, search, unit);
        } catch (RuntimeException | Error e) {
            failure.compareAndSet(null, e);
            throw new Stopped();
        }
        if (value < 0) {
            firstNegative.accumulateAndGet(run, Math::min);
        }
        return value;
    }

    private void randomWorker(AtomicInteger next, PointObjective objective) {
        for (int n = next.getAndIncrement(); n < budget; n = next.getAndIncrement()) {
            if (!admitted(n)) {
                // A run above a counterexample, or a stop: the later runs are above it too.
                return;
            }
            try {
                evaluate(objective, n, 0, uniformPoint(n));
            } catch (Stopped e) {
                return;
            }
        }
    }

    /** Random run {@code n}'s point: drawn from a generator of its own, so it does not matter which thread draws it. */
    double[] uniformPoint(int n) {
        return uniform(new MersenneTwister(new int[] {(int) seed, (int) (seed >>> 32), n, 0x52414e44}));
    }

    private double[] uniform(MersenneTwister random) {
        double[] point = new double[dimensions];
        for (int i = 0; i < dimensions; i++) {
            point[i] = random.nextDouble();
        }
        return point;
    }

    /**
     * One CMA-ES search with its restarts, until its share is spent or the search stops; each
     * generation's points run side by side on {@code runs} ({@link CmaesGenerations}). Restart
     * {@code r} of search {@code s} has a generator of its own, seeded from the seed, s and r.
     */
    private void cmaes(int s, ExecutorService runs, PointObjective objective) {
        int share = share(s);
        MersenneTwister starts = new MersenneTwister(new int[] {(int) seed, (int) (seed >>> 32), s, 0x53544152});
        double[] start = new double[dimensions];
        Arrays.fill(start, 0.5);
        if (s > 0) {
            start = uniform(starts);
        }
        int done = 0;
        for (int restart = 0; done < share; restart++) {
            CmaesGenerations generations = new CmaesGenerations(start, share - done, populationSize(dimensions),
                    new int[] {(int) seed, (int) (seed >>> 32), s, restart, 0x434d4145}, SIGMA);
            List<Double> values = new ArrayList<>();
            for (List<double[]> batch = generations.next(values); !batch.isEmpty(); batch = generations.next(values)) {
                double[] results = runSideBySide(runs, objective, s, done, batch);
                if (results == null) {
                    return;
                }
                for (double result : results) {
                    values.add(forOptimizer(result));
                }
                done += batch.size();
            }
            // Converged with runs to spare: again, from elsewhere.
            start = uniform(starts);
        }
    }

    /**
     * Runs search {@code s}'s points {@code batch}, its runs from its {@code done}-th on, side by
     * side; their values, or null if the search stops (a run not admitted, or one that failed).
     */
    private double[] runSideBySide(ExecutorService runs, PointObjective objective, int s, int done,
                                   List<double[]> batch) {
        List<Future<Double>> results = new ArrayList<>();
        for (int j = 0; j < batch.size(); j++) {
            int run = (done + j) * searches + s;
            double[] point = batch.get(j);
            // Null: the run was not admitted when its turn came (the search stops).
            results.add(runs.submit(() -> admitted(run) ? Double.valueOf(evaluate(objective, run, s, point)) : null));
        }
        double[] values = new double[batch.size()];
        boolean stopped = false;
        for (int j = 0; j < batch.size(); j++) {
            try {
                Double value = results.get(j).get();
                stopped |= value == null;
                values[j] = value == null ? Double.NaN : value;
            } catch (ExecutionException e) {
                // evaluate() has recorded a failure; a Stopped is the search's end.
                stopped = true;
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                cancelled = true;
                stopped = true;
            }
        }
        return stopped ? null : values;
    }

    /** An objective as the optimizer takes it: finite. */
    static double forOptimizer(double value) {
        return Double.isNaN(value) || value > OPTIMIZER_CAP ? OPTIMIZER_CAP : Math.max(value, -OPTIMIZER_CAP);
    }

    private static ThreadFactory daemons(String prefix) {
        AtomicInteger count = new AtomicInteger();
        return task -> {
            Thread thread = new Thread(task, prefix + count.incrementAndGet());
            thread.setDaemon(true);
            return thread;
        };
    }

    /** The search stops: a counterexample below, a cancel, or a failed run. */
    private static final class Stopped extends RuntimeException {
        private static final long serialVersionUID = 1L;

        Stopped() {
            super(null, null, false, false);
        }
    }
}
