package org.starl.sweep.falsify;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/** The optimiser's points come a generation at a time, the start with the first generation. */
class CmaesGenerationsTest {
    private static final int POPULATION = ParallelSearch.populationSize(3);

    private static CmaesGenerations generations(int budget) {
        return new CmaesGenerations(new double[] {0.5, 0.5, 0.5}, budget, POPULATION, new int[] {1, 2, 3}, 0.3);
    }

    private static void value(List<double[]> points, List<Double> known) {
        for (double[] point : points) {
            known.add(point[0] + point[1] + point[2]);
        }
    }

    @Test
    void theStartAndTheFirstGenerationComeTogetherThenOneGenerationAtATime() {
        CmaesGenerations generations = generations(100);
        List<Double> known = new ArrayList<>();
        List<double[]> first = generations.next(known);
        assertThat(first).hasSize(1 + POPULATION);
        assertThat(first.get(0)).containsExactly(0.5, 0.5, 0.5);
        value(first, known);
        List<double[]> second = generations.next(known);
        assertThat(second).hasSize(POPULATION);
        // Asked again with the same values, the optimiser asks for the same points.
        assertThat(generations.next(known)).zipSatisfy(second, (again, before) -> assertThat(again).isEqualTo(before));
        value(second, known);
        assertThat(generations.next(known)).hasSize(POPULATION).allSatisfy(point -> assertThat(point).hasSize(3));
    }

    @Test
    void theBudgetEndsAGenerationShortAndThenTheOptimisation() {
        CmaesGenerations generations = generations(1 + POPULATION + 2);
        List<Double> known = new ArrayList<>();
        List<double[]> first = generations.next(known);
        value(first, known);
        List<double[]> last = generations.next(known);
        assertThat(last).hasSize(2);
        value(last, known);
        assertThat(generations.next(known)).isEmpty();
    }
}
