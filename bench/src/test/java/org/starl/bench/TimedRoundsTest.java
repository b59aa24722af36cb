package org.starl.bench;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.starl.sim.engine.Simulation;

class TimedRoundsTest {
    private static final TimedScenario.Threads ONE = TimedScenario.Threads.fixed(1);
    private static final TimedScenario.Threads TWO = TimedScenario.Threads.fixed(2);
    private static final TimedScenario.Threads CHOSEN = TimedScenario.Threads.chosen(2);

    /** A run of 60 simulated seconds that took {@code wallS}. */
    private static TimedScenario.Outcome took(double wallS, double peakHeapMb) {
        Simulation.Result result = new Simulation.Result(Simulation.EndReason.UNTIL, 60, List.of(), 0, 0, 0, null);
        return new TimedScenario.Outcome(result, wallS, peakHeapMb);
    }

    @Test
    void eachRoundRunsEveryWayOnceAndTheFirstWayTurnsByOneARound() {
        List<String> order = new ArrayList<>();
        TimedRounds.run(4, List.of(ONE, TWO, CHOSEN), threads -> {
            order.add(threads.label("r"));
            return took(1, 0);
        });
        String one = ONE.label("r");
        String two = TWO.label("r");
        String chosen = CHOSEN.label("r");
        assertThat(order).containsExactly(one, two, chosen, two, chosen, one, chosen, one, two, one, two, chosen);
    }

    @Test
    void aWaysSpeedIsTheMedianOfItsRoundsAndItsHeapTheLargest() {
        // One slow outlier per way, as a machine that drifts gives: the median passes it over.
        Map<TimedScenario.Threads, double[]> wallS = Map.of(ONE, new double[] {2, 9, 2.5}, TWO, new double[] {1, 1.2, 8});
        Map<TimedScenario.Threads, int[]> next = Map.of(ONE, new int[1], TWO, new int[1]);
        List<TimedRounds.Way> ways = TimedRounds.run(3, List.of(ONE, TWO), threads -> {
            int k = next.get(threads)[0]++;
            return took(wallS.get(threads)[k], 100 + 10 * k);
        });
        assertThat(ways).extracting(TimedRounds.Way::threads).containsExactly(ONE, TWO);
        assertThat(ways.get(0).medianSpeed()).isEqualTo(60 / 2.5);
        assertThat(ways.get(1).medianSpeed()).isEqualTo(60 / 1.2);
        assertThat(ways.get(0).largestPeakHeapMb()).isEqualTo(120);
        assertThat(ways.get(0).outcomes()).hasSize(3);
    }

    @Test
    void roundsOutsideTheirRangeAreRefused() {
        assertThatThrownBy(() -> TimedRounds.run(0, List.of(ONE), threads -> took(1, 0)))
                .isInstanceOf(IllegalArgumentException.class).hasMessage("rounds must be 1..50, was 0");
        assertThatThrownBy(() -> TimedRounds.run(Benchmark.MAX_ROUNDS + 1, List.of(ONE), threads -> took(1, 0)))
                .isInstanceOf(IllegalArgumentException.class);
    }
}
