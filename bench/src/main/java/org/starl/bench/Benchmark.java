package org.starl.bench;

import java.util.List;

/**
 * One benchmark of {@code starl bench}: a named workload that measures itself and reports
 * figures. Implementations are listed in
 * {@code META-INF/services/org.starl.bench.Benchmark} and found with {@link java.util.ServiceLoader}.
 */
public interface Benchmark {
    /** The most rounds {@link #run(int)} takes. */
    int MAX_ROUNDS = 50;

    /** A short name to select the benchmark on the command line, e.g. {@code dsm-codec}. */
    String name();

    /** One line: what is measured. */
    String description();

    /** Runs the workload (warm-up included) and returns what it measured. */
    List<Figure> run();

    /**
     * {@link #run()}, with each timed run of a benchmark that times simulations (the
     * simulator's) repeated in {@code rounds} rounds and its median reported; the others
     * measure as {@link #run()} does.
     *
     * @throws IllegalArgumentException if {@code rounds} is not in 1..{@value #MAX_ROUNDS}
     */
    default List<Figure> run(int rounds) {
        return run();
    }

    /** One measured figure, e.g. {@code encode+decode, 2.1e6, messages/s}. */
    record Figure(String name, double value, String unit) {
    }

    /**
     * Thrown by {@link #run(int)} when this machine or checkout lacks what the benchmark needs
     * (its message says what); {@code starl bench} says so and goes on with the others.
     */
    final class CannotRunHere extends RuntimeException {
        private static final long serialVersionUID = 1L;

        /** {@code why}: what is missing, in a user's words. */
        public CannotRunHere(String why) {
            super(why);
        }
    }
}
