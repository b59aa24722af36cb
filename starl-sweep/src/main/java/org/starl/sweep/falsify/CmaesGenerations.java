package org.starl.sweep.falsify;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.apache.commons.math3.exception.TooManyEvaluationsException;
import org.apache.commons.math3.optim.InitialGuess;
import org.apache.commons.math3.optim.MaxEval;
import org.apache.commons.math3.optim.SimpleBounds;
import org.apache.commons.math3.optim.nonlinear.scalar.GoalType;
import org.apache.commons.math3.optim.nonlinear.scalar.ObjectiveFunction;
import org.apache.commons.math3.optim.nonlinear.scalar.noderiv.CMAESOptimizer;
import org.apache.commons.math3.random.MersenneTwister;

/**
 * One CMA-ES optimisation over the unit box from one start, asked for its points a generation
 * at a time, so that a generation's points can run side by side.
 *
 * <p>Apache Commons Math's {@link CMAESOptimizer} asks for one value at a time. But the points
 * of a generation are drawn before any of them is valued, and the values are used only after
 * the last: the optimiser first values its start point, then, generation after generation,
 * {@code population} points drawn from the distribution the earlier values shaped. So
 * {@link #next} replays the optimiser from its start on the values known, with a generator
 * seeded afresh, which asks for the same points again, and collects the points past them,
 * answering each with a stand-in, until the optimiser would ask for a point that depends on
 * those stand-ins (the first point of the generation after). The runs are then exactly those of
 * the optimiser valuing one point at a time. Replaying costs the optimiser's own arithmetic once
 * per generation over the generations so far: microseconds a generation for a few parameters,
 * about a millisecond for a hundred (its eigendecomposition), against the tenths of a second and
 * more of each of the generation's runs; and an optimisation ends after {@link #MAX_GENERATIONS}.
 */
final class CmaesGenerations {
    /**
     * The generations of one optimisation at most; then it ends, and the search restarts. It
     * bounds the cost of the replays (quadratic in the generations) on an objective too rough to
     * converge on: 1,000 generations replayed in full cost seconds against the hours of their runs.
     * (CMA-ES also damps its step by it, a little: by 1 - d / 1,000.)
     */
    static final int MAX_GENERATIONS = 1000;

    private final double[] start;
    private final int budget;
    private final int population;
    private final int[] seed;
    private final double sigma;

    /**
     * @param start      the start point, in the unit box
     * @param budget     the most points it may ask for
     * @param population the points of each generation
     * @param seed       the seed of its generator, the same on every replay
     * @param sigma      the initial step, in the unit box
     */
    CmaesGenerations(double[] start, int budget, int population, int[] seed, double sigma) {
        this.start = start.clone();
        this.budget = budget;
        this.population = population;
        this.seed = seed.clone();
        this.sigma = sigma;
    }

    /**
     * The points the optimiser asks for next, given the values of all the points it asked for
     * before (in order, as the optimiser takes them: finite): its start and the first generation
     * together at first, then a generation at a time; fewer where the budget ends. Empty once the
     * optimisation is over: converged, or the budget spent.
     */
    List<double[]> next(List<Double> known) {
        List<double[]> asked = new ArrayList<>();
        int[] count = {0};
        CMAESOptimizer optimizer = new CMAESOptimizer(MAX_GENERATIONS, 0, true, 0, 0, new MersenneTwister(seed), false,
                null);
        ObjectiveFunction function = new ObjectiveFunction(point -> {
            int index = count[0];
            if (index >= budget) {
                throw new Collected();
            }
            if (index < known.size()) {
                count[0]++;
                return known.get(index);
            }
            // Index 0 is the start, then generations of `population` from index 1: the first point of a
            // generation after the first is drawn from the values of the one before.
            boolean dependsOnStandIns = !asked.isEmpty() && index > population && (index - 1) % population == 0;
            if (dependsOnStandIns) {
                throw new Collected();
            }
            count[0]++;
            asked.add(point.clone());
            // Never used: the optimiser reads the generation's values only after its last point.
            return 0.0;
        });
        double[] lower = new double[start.length];
        double[] upper = new double[start.length];
        double[] sigmas = new double[start.length];
        Arrays.fill(upper, 1);
        Arrays.fill(sigmas, sigma);
        try {
            optimizer.optimize(new MaxEval(budget + 1), function, GoalType.MINIMIZE, new InitialGuess(start),
                    new SimpleBounds(lower, upper), new CMAESOptimizer.Sigma(sigmas),
                    new CMAESOptimizer.PopulationSize(population));
        } catch (Collected | TooManyEvaluationsException e) {
            // A generation collected, or the budget met.
        }
        // Returned of itself: it converged, after asking for the points collected, if any.
        return asked;
    }

    /** Stops a replay: the points to run are collected. */
    private static final class Collected extends RuntimeException {
        private static final long serialVersionUID = 1L;

        Collected() {
            super(null, null, false, false);
        }
    }
}
