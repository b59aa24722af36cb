package org.starl.runtime.plan;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import org.starl.runtime.geom.BoxObstacle;
import org.starl.runtime.geom.Clearance;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.RoundObstacle;

class ClearSegmentsPropertyTest {
    private static final double CLEARANCE_MM = 300;
    /** A box and a column close by: points near either, between them and clear of both. */
    private static final Obstacles MAP = new Obstacles(List.of(
            new BoxObstacle(new ItemPosition(2800, 1000, 0), new ItemPosition(3200, 3000, 3000)),
            RoundObstacle.column(new ItemPosition(4000, 2000, 0), 250)));
    private static final ClearSegments SEGMENTS = new ClearSegments(MAP, 2, CLEARANCE_MM);

    /** The search forbids a point's segments untested only where testing them would have refused them all. */
    @Property
    void aPointNotAdmittedEndsNoAllowedSegment(
            @ForAll @DoubleRange(min = 2000, max = 5000) double x, @ForAll @DoubleRange(min = 500, max = 3500) double y,
            @ForAll @DoubleRange(min = 0, max = 6000) double otherX, @ForAll @DoubleRange(min = 0, max = 4000) double otherY) {
        ItemPosition point = ItemPosition.of(x, y);
        ItemPosition other = ItemPosition.of(otherX, otherY);
        if (!SEGMENTS.admits(point)) {
            assertThat(SEGMENTS.allows(point, other)).isFalse();
            assertThat(SEGMENTS.allows(other, point)).isFalse();
        }
    }

    @Property
    void aPointIsAdmittedExactlyWhenItKeepsTheClearance(
            @ForAll @DoubleRange(min = 2000, max = 5000) double x, @ForAll @DoubleRange(min = 500, max = 3500) double y) {
        ItemPosition point = ItemPosition.of(x, y);
        assertThat(SEGMENTS.admits(point)).isEqualTo(MAP.distanceMm(point, 2) >= CLEARANCE_MM);
        assertThat(SEGMENTS.admits(point)).isEqualTo(Clearance.segmentClear(point, point, MAP, 2, CLEARANCE_MM));
    }
}
