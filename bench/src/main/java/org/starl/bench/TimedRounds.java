package org.starl.bench;

import java.util.ArrayList;
import java.util.List;
import java.util.function.Function;
import org.apache.commons.math3.stat.descriptive.rank.Median;

/**
 * Timed runs of one scenario in several ways (threads), repeated in rounds: each round runs
 * every way once, the order turned by one way a round, so that no way always runs first, on the
 * coldest JIT, or last, on the warmest; a way's speed is the median of its rounds. On a machine
 * whose speed drifts (a shared or virtual one), one run of each, always in the same order,
 * favours whichever comes later.
 */
final class TimedRounds {
    /** What one way measured over the rounds. */
    record Way(TimedScenario.Threads threads, List<TimedScenario.Outcome> outcomes) {
        /** The median speed over the rounds, in simulated seconds per wall-clock second. */
        double medianSpeed() {
            return new Median().evaluate(outcomes.stream().mapToDouble(TimedScenario.Outcome::speed).toArray());
        }

        /** The largest peak heap of the rounds (there is at least one), in MB. */
        double largestPeakHeapMb() {
            return outcomes.stream().mapToDouble(TimedScenario.Outcome::peakHeapMb).max().getAsDouble();
        }

        /** The first round's outcome: every round's run is the same run, only timed again. */
        TimedScenario.Outcome first() {
            return outcomes.get(0);
        }
    }

    private TimedRounds() {
    }

    /**
     * Runs {@code run} for every way of {@code ways} in each of {@code rounds} rounds, round
     * {@code r} starting with way {@code r mod ways}; returns the ways in the order given.
     *
     * @throws IllegalArgumentException if {@code rounds} is not in 1..{@value Benchmark#MAX_ROUNDS}
     */
    static List<Way> run(int rounds, List<TimedScenario.Threads> ways,
                         Function<TimedScenario.Threads, TimedScenario.Outcome> run) {
        if (rounds < 1 || rounds > Benchmark.MAX_ROUNDS) {
            throw new IllegalArgumentException("rounds must be 1.." + Benchmark.MAX_ROUNDS + ", was " + rounds);
        }
        List<List<TimedScenario.Outcome>> outcomes = new ArrayList<>();
        for (int k = 0; k < ways.size(); k++) {
            outcomes.add(new ArrayList<>());
        }
        for (int round = 0; round < rounds; round++) {
            for (int step = 0; step < ways.size(); step++) {
                int way = (round + step) % ways.size();
                outcomes.get(way).add(run.apply(ways.get(way)));
            }
        }
        List<Way> measured = new ArrayList<>();
        for (int k = 0; k < ways.size(); k++) {
            measured.add(new Way(ways.get(k), outcomes.get(k)));
        }
        return measured;
    }

    /** One thread, and where there are more cores, one per core and the run's own choice. */
    static List<TimedScenario.Threads> waysOnThisMachine() {
        int cores = Runtime.getRuntime().availableProcessors();
        return cores > 1
                ? List.of(TimedScenario.Threads.fixed(1), TimedScenario.Threads.fixed(cores),
                        TimedScenario.Threads.chosen(cores))
                : List.of(TimedScenario.Threads.fixed(1));
    }
}
