package org.starl.runtime.control;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.starl.runtime.avoid.NeighbourSource;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacle;
import org.starl.runtime.geom.RoundObstacle;

/**
 * Which robots a plan after a blocked call counts as columns, and how wide: standing ones near
 * the robot, as wide as body and clearance, narrowed to leave the start and the target clear,
 * the nearest few only.
 */
class StandingRobotsTest {
    private static final double BODY_MM = 150;
    private static final double AVOIDANCE_CLEARANCE_MM = 60;
    private static final double PLAN_CLEARANCE_MM = 200;
    private static final ItemPosition START = ItemPosition.of(1000, 1000);
    private static final ItemPosition TARGET = ItemPosition.of(9000, 1000);

    /** Robots at {@code (x, y, z, vx)}, radius 150 mm, ids in order. */
    private static NeighbourSource robots(double[]... robots) {
        return (atX, atY, rangeMm, into) -> {
            for (int id = 0; id < robots.length; id++) {
                double[] r = robots[id];
                if (Math.hypot(r[0] - atX, r[1] - atY) <= rangeMm) {
                    into.add(id, r[0], r[1], r[2], r[3], 0, BODY_MM);
                }
            }
        };
    }

    private static List<RoundObstacle> columns(int dims, double[]... around) {
        StandingRobots standing = new StandingRobots(robots(around), BODY_MM, AVOIDANCE_CLEARANCE_MM, 0,
                PLAN_CLEARANCE_MM, dims);
        return standing.near(START, TARGET).items().stream().map(RoundObstacle.class::cast).toList();
    }

    @Test
    void aStandingRobotIsAColumnOfItsBodyAndTheClearanceAMovingOneIsNothing() {
        List<RoundObstacle> columns = columns(2, new double[] {2000, 1000, 0, 0}, new double[] {2000, 1600, 0, 300});
        assertThat(columns).hasSize(1);
        assertThat(columns.get(0).center()).isEqualTo(ItemPosition.of(2000, 1000));
        assertThat(columns.get(0).radiusMm()).isEqualTo(BODY_MM + AVOIDANCE_CLEARANCE_MM);
        assertThat(columns.get(0).column()).isTrue();
    }

    @Test
    void aColumnNearTheStartIsNarrowedToLeaveItClearAndOneTouchingItIsLeftOut() {
        // 400 mm away: 400 - 200 = 200 mm of column, less than body and clearance, more than the body.
        List<RoundObstacle> near = columns(2, new double[] {1400, 1000, 0, 0});
        assertThat(near).singleElement().extracting(RoundObstacle::radiusMm).isEqualTo(200.0);
        // 320 mm away: 120 mm of column would not cover the body; it is left to avoidance.
        assertThat(columns(2, new double[] {1320, 1000, 0, 0})).isEmpty();
        // On the target: left to the blocked give-up.
        assertThat(columns(2, new double[] {9000, 1100, 0, 0})).isEmpty();
    }

    @Test
    void onlyTheNearestFewCountAndAnAircraftOverheadDoesNotForAGroundRobot() {
        double[][] crowd = new double[12][];
        for (int i = 0; i < crowd.length; i++) {
            crowd[i] = new double[] {1000 + 600 + 300 * i, 2000, 0, 0};
        }
        List<RoundObstacle> nearest = columns(2, crowd);
        assertThat(nearest).hasSize(StandingRobots.MOST);
        assertThat(nearest).extracting(column -> column.center().x())
                .containsExactly(1600.0, 1900.0, 2200.0, 2500.0, 2800.0, 3100.0, 3400.0, 3700.0);
        assertThat(columns(2, new double[] {2000, 1000, 1000, 0})).isEmpty();
        assertThat(columns(3, new double[] {2000, 1000, 1000, 0})).as("an aircraft 1 m above a robot at 0")
                .isEmpty();
        assertThat(columns(3, new double[] {2000, 1000, 200, 0})).hasSize(1);
    }

    @Test
    void nobodyStandingNearGivesNoObstacle() {
        assertThat(columns(2).stream().map(Obstacle.class::cast)).isEmpty();
        assertThat(columns(2, new double[] {7000, 4000, 0, 0})).as("beyond the reach").isEmpty();
    }
}
