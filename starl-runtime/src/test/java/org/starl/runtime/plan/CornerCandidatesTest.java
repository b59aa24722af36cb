package org.starl.runtime.plan;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.starl.runtime.geom.BoxObstacle;
import org.starl.runtime.geom.Clearance;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.PlanarPoint;
import org.starl.runtime.geom.PrismObstacle;
import org.starl.runtime.geom.RoundObstacle;

class CornerCandidatesTest {
    private static final double CLEARANCE_MM = 200;
    private static final Obstacles BOX = new Obstacles(List.of(
            new BoxObstacle(new ItemPosition(0, 0, 0), new ItemPosition(400, 2000, 3000))));

    @Test
    void aBoxHasAFanOfFiveAtEachCornerEachClearAndJoinedByClearChords() {
        List<ItemPosition> candidates = CornerCandidates.around(BOX, CLEARANCE_MM, new double[] {0});
        assertThat(candidates).hasSize(4 * 5);
        for (ItemPosition candidate : candidates) {
            assertThat(BOX.distanceMm(candidate, 2)).isGreaterThanOrEqualTo(CLEARANCE_MM)
                    .isLessThan(CLEARANCE_MM * 1.03);
        }
        for (int corner = 0; corner < 4; corner++) {
            for (int k = 0; k + 1 < 5; k++) {
                ItemPosition a = candidates.get(corner * 5 + k);
                ItemPosition b = candidates.get(corner * 5 + k + 1);
                assertThat(Clearance.segmentClear(a, b, BOX, 2, CLEARANCE_MM)).as("chord %s - %s", a, b).isTrue();
            }
        }
    }

    @Test
    void eitherOrientationOfAnOutlineGivesTheSameCandidates() {
        List<PlanarPoint> square = List.of(new PlanarPoint(0, 0), new PlanarPoint(1000, 0), new PlanarPoint(1000, 1000),
                new PlanarPoint(0, 1000));
        List<PlanarPoint> reversed = new ArrayList<>(square);
        Collections.reverse(reversed);
        List<String> forward = rounded(CornerCandidates.around(prism(square), CLEARANCE_MM, new double[] {0}));
        List<String> backward = rounded(CornerCandidates.around(prism(reversed), CLEARANCE_MM, new double[] {0}));
        assertThat(backward).containsExactlyInAnyOrderElementsOf(forward);
    }

    @Test
    void theReflexCornerOfAnLShapeGetsNone() {
        // An L: the corner at (500, 500) points into the shape.
        List<PlanarPoint> l = List.of(new PlanarPoint(0, 0), new PlanarPoint(1000, 0), new PlanarPoint(1000, 500),
                new PlanarPoint(500, 500), new PlanarPoint(500, 1000), new PlanarPoint(0, 1000));
        List<ItemPosition> candidates = CornerCandidates.around(prism(l), CLEARANCE_MM, new double[] {0});
        assertThat(candidates).hasSize(5 * 5);
        assertThat(candidates).allMatch(c -> Math.hypot(c.x() - 500, c.y() - 500) > 2 * CLEARANCE_MM);
    }

    @Test
    void everyHeightGetsItsOwnCandidates() {
        List<ItemPosition> candidates = CornerCandidates.around(BOX, CLEARANCE_MM, new double[] {500, 1500});
        assertThat(candidates).hasSize(2 * 4 * 5);
        assertThat(candidates).extracting(ItemPosition::z).containsOnly(500.0, 1500.0);
    }

    @Test
    void aRoundObstacleGetsCandidatesRoundItsCircumscribedPolygonEachClearOfTheCircle() {
        Obstacles ball = new Obstacles(List.of(RoundObstacle.ball(new ItemPosition(1000, 1000, 0), 400)));
        List<ItemPosition> candidates = CornerCandidates.around(ball, CLEARANCE_MM, new double[] {0});
        // Each corner of the 16-gon turns by 22.5 degrees, one fan step (two when rounding makes it a hair more).
        assertThat(candidates).hasSizeBetween(RoundObstacle.FOOTPRINT_SIDES * 2, RoundObstacle.FOOTPRINT_SIDES * 3);
        for (ItemPosition candidate : candidates) {
            assertThat(ball.distanceMm(candidate, 2)).isGreaterThanOrEqualTo(CLEARANCE_MM)
                    .isLessThan(CLEARANCE_MM * 1.2);
        }
        // Going round, each candidate's chord to the next keeps the clearance.
        for (int i = 0; i < candidates.size(); i++) {
            ItemPosition a = candidates.get(i);
            ItemPosition b = candidates.get((i + 1) % candidates.size());
            assertThat(Clearance.segmentClear(a, b, ball, 2, CLEARANCE_MM)).as("chord %s - %s", a, b).isTrue();
        }
    }

    private static Obstacles prism(List<PlanarPoint> outline) {
        return new Obstacles(List.of(new PrismObstacle(outline, 0, 3000)));
    }

    private static List<String> rounded(List<ItemPosition> points) {
        List<String> out = new ArrayList<>();
        for (ItemPosition p : points) {
            out.add(Math.round(p.x() * 1000) / 1000.0 + "," + Math.round(p.y() * 1000) / 1000.0);
        }
        return out;
    }
}
