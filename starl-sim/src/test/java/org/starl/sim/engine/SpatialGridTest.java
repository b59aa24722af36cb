package org.starl.sim.engine;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import net.jqwik.api.constraints.IntRange;
import org.junit.jupiter.api.Test;
import org.starl.runtime.random.RandomSource;

/** A walk of the grid gives every robot within the distance once, in cell then id order, and no robot left out. */
class SpatialGridTest {
    private static final double SIDE_MM = 10_000;

    @Property(tries = 300)
    void aWalkGivesEveryRobotInReachOnceInCellThenIdOrder(@ForAll long seed,
                                                           @ForAll @IntRange(min = 0, max = 60) int robots,
                                                           @ForAll @DoubleRange(min = 100, max = 4000) double cellMm,
                                                           @ForAll @DoubleRange(min = 0, max = 6000) double radiusMm) {
        RandomSource random = RandomSource.seeded(seed);
        double[] x = new double[robots];
        double[] y = new double[robots];
        boolean[] present = new boolean[robots];
        for (int i = 0; i < robots; i++) {
            // Some outside the grid's bounds: they go to its edge cells.
            x[i] = random.nextDouble(-1000, SIDE_MM + 1000);
            y[i] = random.nextDouble(-1000, SIDE_MM + 1000);
            present[i] = random.chance(0.9);
        }
        SpatialGrid grid = new SpatialGrid(0, 0, SIDE_MM, SIDE_MM, cellMm, robots);
        grid.rebuild(x, y, present, robots);
        SpatialGrid.Walk walk = grid.walk();
        int columns = (int) Math.ceil(SIDE_MM / cellMm) + 1;
        for (int query = 0; query < 5; query++) {
            double atX = random.nextDouble(-500, SIDE_MM + 500);
            double atY = random.nextDouble(-500, SIDE_MM + 500);
            List<Integer> walked = new ArrayList<>();
            for (int robot = walk.from(atX, atY, radiusMm); robot >= 0; robot = walk.next()) {
                walked.add(robot);
            }
            Set<Integer> distinct = new HashSet<>(walked);
            assertThat(distinct).as("each robot once").hasSize(walked.size());
            for (int i = 0; i < robots; i++) {
                boolean inReach = Math.hypot(x[i] - atX, y[i] - atY) <= radiusMm;
                if (present[i] && inReach) {
                    assertThat(distinct).as("robot %d in reach", i).contains(i);
                }
                if (!present[i]) {
                    assertThat(distinct).as("robot %d left out of the grid", i).doesNotContain(i);
                }
            }
            for (int k = 1; k < walked.size(); k++) {
                int before = walked.get(k - 1);
                int after = walked.get(k);
                long cellBefore = cell(x[before], y[before], cellMm, columns);
                long cellAfter = cell(x[after], y[after], cellMm, columns);
                assertThat(cellBefore < cellAfter || cellBefore == cellAfter && before < after)
                        .as("cell then id order").isTrue();
            }
        }
    }

    @Test
    void aWalkOverAnEmptyGridEndsAtOnceAndStaysEnded() {
        SpatialGrid grid = new SpatialGrid(0, 0, SIDE_MM, SIDE_MM, 1000, 4);
        grid.rebuild(new double[4], new double[4], new boolean[4], 4);
        SpatialGrid.Walk walk = grid.walk();
        assertThat(walk.from(5000, 5000, 20_000)).isEqualTo(-1);
        assertThat(walk.next()).isEqualTo(-1);
    }

    /** The row-major cell of a point, as the grid clamps it. */
    private static long cell(double x, double y, double cellMm, int columns) {
        int column = Math.max(0, Math.min(columns - 1, (int) Math.floor(x / cellMm)));
        int row = Math.max(0, Math.min(columns - 1, (int) Math.floor(y / cellMm)));
        return (long) row * columns + column;
    }
}
