package org.starl.runtime.geom;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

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
}
