package org.starl.runtime.geom;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.Test;

class GeometryTest {
    private static final double TOLERANCE_MM = 1e-9;
    /** The wall of the paper's first experiment. */
    private final BoxObstacle wall = new BoxObstacle(new ItemPosition(2300, 0, 0), new ItemPosition(2700, 2000, 3000));

    @Test
    void distanceToABoxIsZeroInsideAndEuclideanOutside() {
        assertThat(wall.distanceMm(new ItemPosition(2500, 1000, 500), 3)).isZero();
        assertThat(wall.distanceMm(new ItemPosition(2000, 1000, 0), 3)).isCloseTo(300, within(TOLERANCE_MM));
        assertThat(wall.distanceMm(new ItemPosition(2000, 2400, 0), 3)).isCloseTo(500, within(TOLERANCE_MM));
    }

    @Test
    void anUnsafeSetIsAnUnmodifiableListOfItsObstaclesEqualToAnyListOfThem() {
        RoundObstacle ball = RoundObstacle.ball(new ItemPosition(1000, 1000, 0), 100);
        Obstacles unsafe = new Obstacles(List.of(wall, ball));
        assertThat(unsafe.items()).containsExactly(wall, ball);
        assertThat(unsafe).isEqualTo(new Obstacles(new ArrayList<>(List.of(wall, ball))));
        assertThat(unsafe.items()).isEqualTo(List.of(wall, ball)).hasSameHashCodeAs(List.of(wall, ball));
        assertThatThrownBy(() -> unsafe.items().add(ball)).isInstanceOf(UnsupportedOperationException.class);
        assertThatThrownBy(() -> unsafe.items().set(0, ball)).isInstanceOf(UnsupportedOperationException.class);
        assertThatThrownBy(() -> new Obstacles(Arrays.asList(wall, null)))
                .isInstanceOf(NullPointerException.class);
        assertThat(unsafe.distanceMm(new ItemPosition(1000, 1300, 0), 2)).isCloseTo(200, within(TOLERANCE_MM));
    }

    @Test
    void groundRobotsIgnoreHeight() {
        ItemPosition above = new ItemPosition(2500, 1000, 4000);
        assertThat(wall.distanceMm(above, 3)).isCloseTo(1000, within(TOLERANCE_MM));
        assertThat(wall.distanceMm(above, 2)).isZero();
    }

    @Test
    void distanceToAPrism() {
        PrismObstacle triangle = new PrismObstacle(
                List.of(new PlanarPoint(0, 0), new PlanarPoint(1000, 0), new PlanarPoint(0, 1000)), 0, 500);
        assertThat(triangle.distanceMm(new ItemPosition(100, 100, 0), 2)).isZero();
        assertThat(triangle.distanceMm(new ItemPosition(500, -300, 0), 2)).isCloseTo(300, within(TOLERANCE_MM));
        assertThat(triangle.distanceMm(new ItemPosition(1000, 1000, 0), 2))
                .isCloseTo(Math.sqrt(2) * 500, within(1e-6));
        assertThat(triangle.distanceMm(new ItemPosition(100, 100, 900), 3)).isCloseTo(400, within(TOLERANCE_MM));
    }

    @Test
    void theEmptySetIsInfinitelyFar() {
        assertThat(Obstacles.NONE.distanceMm(ItemPosition.ORIGIN, 3)).isInfinite();
        assertThat(new Obstacles(List.of(wall)).distanceMm(new ItemPosition(2000, 1000, 0), 2))
                .isCloseTo(300, within(TOLERANCE_MM));
    }

    @Test
    void malformedShapesAreRefused() {
        assertThatThrownBy(() -> new BoxObstacle(new ItemPosition(1, 0, 0), ItemPosition.ORIGIN))
                .hasMessageContaining("exceeds");
        assertThatThrownBy(() -> new PrismObstacle(List.of(new PlanarPoint(0, 0), new PlanarPoint(1, 1)), 0, 1))
                .hasMessageContaining("at least 3 corners");
    }

    @Test
    void floatsPrintAsTheShortestDecimalWithAPoint() {
        assertThat(StarlText.ofFloat(16.0)).isEqualTo("16.0");
        assertThat(StarlText.ofFloat(16.25)).isEqualTo("16.25");
        assertThat(StarlText.ofFloat(0.1)).isEqualTo("0.1");
        assertThat(StarlText.ofFloat(0.1 + 0.2)).isEqualTo("0.30000000000000004");
        assertThat(StarlText.ofFloat(-2.5)).isEqualTo("-2.5");
        assertThat(StarlText.ofFloat(2.0e-3)).isEqualTo("0.002");
        assertThat(StarlText.ofFloat(1e20)).isEqualTo("1.0E20");
        assertThat(new ItemPosition(1, 2.5, 0).toString()).isEqualTo("(1.0, 2.5, 0.0)");
        assertThat(StarlText.of(List.of(1L, 2L))).isEqualTo("[1, 2]");
    }
    @Test
    void aBallIsADiscToAGroundRobotAndASphereToAnAircraft() {
        RoundObstacle ball = RoundObstacle.ball(new ItemPosition(1000, 1000, 0), 600);
        ItemPosition above = new ItemPosition(1000, 1000, 1000);
        assertThat(ball.distanceMm(above, 2)).as("straight above, in the plane").isZero();
        assertThat(ball.distanceMm(above, 3)).as("straight above, in space").isCloseTo(400, within(TOLERANCE_MM));
        ItemPosition aside = new ItemPosition(1000 + 300, 1000 + 400, 1200);
        assertThat(ball.distanceMm(aside, 2)).isZero();
        assertThat(ball.distanceMm(aside, 3)).isCloseTo(Math.sqrt(300 * 300 + 400 * 400 + 1200 * 1200) - 600,
                within(TOLERANCE_MM));
        assertThat(ball.distanceMm(new ItemPosition(2000, 1000, 0), 2)).isCloseTo(400, within(TOLERANCE_MM));
        assertThat(ball.distanceMm(new ItemPosition(1100, 1000, 0), 3)).as("inside").isZero();
    }

    @Test
    void aColumnIsMeasuredInThePlaneWhateverTheRobot() {
        RoundObstacle column = RoundObstacle.column(new ItemPosition(1000, 1000, 0), 600);
        ItemPosition high = new ItemPosition(1000, 2000, 2500);
        assertThat(column.distanceMm(high, 3)).isCloseTo(400, within(TOLERANCE_MM));
        assertThat(column.distanceMm(high, 2)).isCloseTo(400, within(TOLERANCE_MM));
        assertThat(column.distanceMm(new ItemPosition(1000, 1000, 2500), 3)).as("in the air above").isZero();
    }

    @Test
    void theFootprintOfARoundObstacleContainsItsCircle() {
        ItemPosition center = new ItemPosition(-200, 300, 50);
        RoundObstacle ball = RoundObstacle.ball(center, 500);
        List<PlanarPoint> outline = ball.footprint();
        assertThat(outline).hasSize(RoundObstacle.FOOTPRINT_SIDES);
        PrismObstacle polygon = new PrismObstacle(outline, 0, 0);
        for (int k = 0; k < 360; k++) {
            double angle = Math.toRadians(k + 0.5);
            ItemPosition onCircle = new ItemPosition(center.x() + 500 * Math.cos(angle),
                    center.y() + 500 * Math.sin(angle), 0);
            assertThat(polygon.distanceMm(onCircle, 2)).as("%s on the circle", onCircle).isZero();
        }
        // ... and hugs it: no corner more than r / cos(pi/16), about 2% out.
        for (PlanarPoint corner : outline) {
            double out = Math.hypot(corner.x() - center.x(), corner.y() - center.y());
            assertThat(out).isCloseTo(500 / Math.cos(Math.PI / 16), within(1e-6));
        }
    }

    @Test
    void aRoundObstacleNeedsAFiniteCentreAndAFiniteRadiusOfAtLeastZero() {
        assertThatThrownBy(() -> RoundObstacle.ball(ItemPosition.ORIGIN, -1)).hasMessageContaining(">= 0");
        assertThatThrownBy(() -> RoundObstacle.column(ItemPosition.ORIGIN, Double.NaN)).hasMessageContaining("finite");
        assertThatThrownBy(() -> RoundObstacle.ball(ItemPosition.ORIGIN, Double.POSITIVE_INFINITY))
                .hasMessageContaining("finite");
        assertThatThrownBy(() -> RoundObstacle.ball(new ItemPosition(Double.NaN, 0, 0), 1))
                .hasMessageContaining("centre");
        assertThat(RoundObstacle.ball(ItemPosition.ORIGIN, 0).distanceMm(ItemPosition.of(3, 4), 2))
                .isCloseTo(5, within(TOLERANCE_MM));
    }

    @Test
    void aUnionHoldsTheObstaclesOfBothSets() {
        Obstacles walls = new Obstacles(List.of(wall));
        Obstacles robot = new Obstacles(List.of(RoundObstacle.ball(ItemPosition.of(1000, 1000), 300)));
        Obstacles both = walls.union(robot);
        assertThat(both.items()).containsExactly(wall, robot.items().get(0));
        assertThat(both.distanceMm(ItemPosition.of(1000, 1500), 2)).isCloseTo(200, within(TOLERANCE_MM));
        assertThat(both.distanceMm(ItemPosition.of(2200, 1000), 2)).isCloseTo(100, within(TOLERANCE_MM));
        assertThat(Obstacles.NONE.union(robot)).isEqualTo(robot);
        assertThat(walls.union(Obstacles.NONE)).isEqualTo(walls);
        assertThat(Obstacles.NONE.union(Obstacles.NONE).isEmpty()).isTrue();
    }

    @Test
    void aSegmentPastABallIsClearOnlyWhereItKeepsTheClearance() {
        Obstacles ball = new Obstacles(List.of(RoundObstacle.ball(ItemPosition.of(1000, 1000), 500)));
        // Passing 700 mm from the centre: 200 mm from the ball.
        ItemPosition a = ItemPosition.of(0, 1700);
        ItemPosition b = ItemPosition.of(2000, 1700);
        assertThat(Clearance.segmentClear(a, b, ball, 2, 199)).isTrue();
        assertThat(Clearance.segmentClear(a, b, ball, 2, 201)).isFalse();
        // An aircraft 1300 mm above the centre passes 800 mm over the sphere, but through the column.
        ItemPosition highA = new ItemPosition(0, 1000, 1300);
        ItemPosition highB = new ItemPosition(2000, 1000, 1300);
        assertThat(Clearance.segmentClear(highA, highB, ball, 3, 700)).isTrue();
        Obstacles column = new Obstacles(List.of(RoundObstacle.column(ItemPosition.of(1000, 1000), 500)));
        assertThat(Clearance.segmentClear(highA, highB, column, 3, 1)).isFalse();
    }

    @Test
    void aSegmentTooLongToHalveDownToTheResolutionIsNotClearAndAnswersAtOnce() {
        Obstacles ball = new Obstacles(List.of(RoundObstacle.ball(ItemPosition.of(0, 1000), 500)));
        // Across the ball's side at a glitched 1e300 mm either way, and at Double.MAX_VALUE / 4.
        assertThat(Clearance.segmentClear(ItemPosition.of(-1e300, 0), ItemPosition.of(1e300, 0), ball, 2, 100))
                .isFalse();
        double huge = Double.MAX_VALUE / 4;
        assertThat(Clearance.segmentClear(ItemPosition.of(-huge, -huge), ItemPosition.of(huge, huge), ball, 3, 100))
                .isFalse();
        assertThat(Clearance.segmentClear(ItemPosition.of(Double.NaN, 0), ItemPosition.of(0, 0), ball, 2, 100))
                .isFalse();
        // Long, but within the halvings: judged as any other.
        assertThat(Clearance.segmentClear(ItemPosition.of(-1e15, 0), ItemPosition.of(1e15, 0), ball, 2, 100))
                .isTrue();
        assertThat(Clearance.segmentClear(ItemPosition.of(-1e15, 1000), ItemPosition.of(1e15, 1000), ball, 2, 100))
                .isFalse();
    }
}
