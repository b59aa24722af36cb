package org.starl.bench;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.starl.runtime.random.RandomSource;

/** The geometry benchmark compares like with like: each JOML form does the hand-written one's job. */
class GeometryWorkloadsTest {

    @Test
    void everyJomlFormAgreesWithItsHandWrittenOneBeyondTheLastBitsSaveOnSegmentsOfNoLength() {
        GeometryWorkloads work = new GeometryWorkloads(RandomSource.seeded(7), 2_000);
        List<GeometryWorkloads.Comparison> comparisons = work.compare();
        assertThat(comparisons).extracting(GeometryWorkloads.Comparison::what).containsExactly(
                "segment distance 3-D", "segment distance planar", "clearance", "yaw, Vector3d.rotateZ",
                "yaw, Quaterniond");
        for (GeometryWorkloads.Comparison c : comparisons) {
            assertThat(c.count()).isEqualTo(2_000);
            // Below a micrometre (the figure is in 1e-9 of the unit): rounding, not another formula.
            assertThat(c.largestDifference()).as(c.what()).isLessThan(1e3);
            // One input in a hundred is a segment of no length, where JOML divides by zero.
            assertThat(c.notANumber()).as(c.what()).isEqualTo(c.what().startsWith("segment") ? 20 : 0);
        }
        assertThat(work.segmentsHand()).isPositive();
        assertThat(work.clearanceHand()).isCloseTo(work.clearanceJoml(), org.assertj.core.data.Offset.offset(1e-6));
    }
}
