package org.starl.sweep.falsify;

import java.util.Arrays;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.Semaphore;
import java.util.concurrent.ThreadFactory;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicReference;
import org.apache.commons.math3.exception.TooManyEvaluationsException;
import org.apache.commons.math3.optim.InitialGuess;
import org.apache.commons.math3.optim.MaxEval;
import org.apache.commons.math3.optim.SimpleBounds;
import org.apache.commons.math3.optim.nonlinear.scalar.GoalType;
import org.apache.commons.math3.optim.nonlinear.scalar.ObjectiveFunction;
import org.apache.commons.math3.optim.nonlinear.scalar.noderiv.CMAESOptimizer;
import org.apache.commons.math3.random.MersenneTwister;

/**
 * The search over the unit box [0, 1]^d, on {@code jobs} threads, deterministic whatever the
 * threads' timing: every run has a number fixed by the method alone, and what a run is given
 * depends only on the runs before it in its own search.
 *
 * <p>CMA-ES: {@code searches} independent CMA-ES searches (Apache Commons Math's
 * {@link CMAESOptimizer}, which asks for one point at a time) side by side, each on its share of
 * the budget; search 0 starts at the box's centre, the others at uniform points, and a search
 * that converges before its share is spent starts again at a new uniform point. Search
 * {@code s}'s {@code k}-th run is run {@code k × searches + s}. Random: run {@code n} is the
 * {@code n}-th uniform point of the seed, the runs in parallel.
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
        int threads = method == Method.random ? Math.min(jobs, budget) : Math.min(searches, budget);
        Semaphore slots = new Semaphore(jobs, true);
        ExecutorService pool = Executors.newFixedThreadPool(Math.max(1, threads), daemons());
        try {
            Future<?>[] tasks = new Future<?>[threads];
            if (method == Method.random) {
                AtomicInteger next = new AtomicInteger();
                for (int t = 0; t < threads; t++) {
                    tasks[t] = pool.submit(() -> randomWorker(next, objective));
                }
            } else {
                for (int s = 0; s < threads; s++) {
                    int search = s;
                    tasks[s] = pool.submit(() -> cmaes(search, slots, objective));
                }
            }
            for (Future<?> task : tasks) {
                try {
                    task.get();
                } catch (java.util.concurrent.ExecutionException e) {
                    failure.compareAndSet(null, e.getCause());
                    cancelled = true;
                }
            }
        } finally {
            pool.shutdownNow();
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

    /** One CMA-ES search with its restarts, until its share is spent or the search stops. */
    private void cmaes(int s, Semaphore slots, PointObjective objective) {
        int share = share(s);
        MersenneTwister steps = new MersenneTwister(new int[] {(int) seed, (int) (seed >>> 32), s, 0x434d4145});
        MersenneTwister starts = new MersenneTwister(new int[] {(int) seed, (int) (seed >>> 32), s, 0x53544152});
        double[] lower = new double[dimensions];
        double[] upper = new double[dimensions];
        Arrays.fill(upper, 1);
        double[] sigma = new double[dimensions];
        Arrays.fill(sigma, SIGMA);
        double[] start = new double[dimensions];
        Arrays.fill(start, 0.5);
        if (s > 0) {
            start = uniform(starts);
        }
        int[] done = {0};
        while (done[0] < share) {
            CMAESOptimizer optimizer = new CMAESOptimizer(Integer.MAX_VALUE, 0, true, 0, 0, steps, false, null);
            ObjectiveFunction function = new ObjectiveFunction(point -> {
                if (done[0] >= share) {
                    throw new Spent();
                }
                int run = done[0] * searches + s;
                done[0]++;
                if (!admitted(run)) {
                    throw new Stopped();
                }
                slots.acquireUninterruptibly();
                try {
                    return forOptimizer(evaluate(objective, run, s, point.clone()));
                } finally {
                    slots.release();
                }
            });
            try {
                optimizer.optimize(new MaxEval(share - done[0] + 1), function, GoalType.MINIMIZE,
                        new InitialGuess(start), new SimpleBounds(lower, upper), new CMAESOptimizer.Sigma(sigma),
                        new CMAESOptimizer.PopulationSize(populationSize(dimensions)));
            } catch (Spent | TooManyEvaluationsException e) {
                return;
            } catch (Stopped e) {
                return;
            }
            // Converged with runs to spare: again, from elsewhere.
            start = uniform(starts);
        }
    }

    /** An objective as the optimizer takes it: finite. */
    static double forOptimizer(double value) {
        return Double.isNaN(value) || value > OPTIMIZER_CAP ? OPTIMIZER_CAP : Math.max(value, -OPTIMIZER_CAP);
    }

    private static ThreadFactory daemons() {
        AtomicInteger count = new AtomicInteger();
        return task -> {
            Thread thread = new Thread(task, "starl-falsify-" + count.incrementAndGet());
            thread.setDaemon(true);
            return thread;
        };
    }

    /** A search's share is spent. */
    private static final class Spent extends RuntimeException {
        private static final long serialVersionUID = 1L;

        Spent() {
            super(null, null, false, false);
        }
    }

    /** The search stops: a counterexample below, a cancel, or a failed run. */
    private static final class Stopped extends RuntimeException {
        private static final long serialVersionUID = 1L;

        Stopped() {
            super(null, null, false, false);
        }
    }
}
