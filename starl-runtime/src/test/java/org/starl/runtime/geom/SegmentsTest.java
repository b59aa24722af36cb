package org.starl.runtime.geom;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;
import org.starl.runtime.random.RandomSource;

class SegmentsTest {

    @Test
    void theDistanceIsToTheClosestPointOfTheSegment() {
        ItemPosition a = new ItemPosition(0, 0, 0);
        ItemPosition b = new ItemPosition(1000, 0, 0);
        assertThat(Segments.distanceMm(new ItemPosition(500, 300, 0), a, b, 2)).isCloseTo(300, within(1e-9));
        assertThat(Segments.distanceMm(new ItemPosition(-300, 400, 0), a, b, 2)).as("beyond a")
                .isCloseTo(500, within(1e-9));
        assertThat(Segments.distanceMm(new ItemPosition(1300, -400, 0), a, b, 2)).as("beyond b")
                .isCloseTo(500, within(1e-9));
        assertThat(Segments.distanceMm(new ItemPosition(500, 300, 400), a, b, 3)).isCloseTo(500, within(1e-9));
        assertThat(Segments.distanceMm(new ItemPosition(500, 300, 400), a, b, 2)).as("height ignored")
                .isCloseTo(300, within(1e-9));
    }

    @Test
    void aSegmentOfNoLengthIsItsEnd() {
        ItemPosition a = new ItemPosition(100, 100, 100);
        assertThat(Segments.distanceMm(new ItemPosition(400, 500, 100), a, a, 3)).isCloseTo(500, within(1e-9));
        assertThat(Segments.distanceMm(new ItemPosition(400, 500, 100), a, a, 2)).isCloseTo(500, within(1e-9));
        assertThat(Segments.planarDistanceMm(3, 4, 0, 0, 0, 0)).isEqualTo(5);
    }

    /** The arithmetic the reach-avoid controller had before: the distances must not move by an ulp. */
    @Test
    void theDistanceIsBitForBitTheControllersOldOne() {
        RandomSource random = RandomSource.seeded(5);
        for (int i = 0; i < 20_000; i++) {
            ItemPosition p = point(random);
            ItemPosition a = point(random);
            ItemPosition b = i % 10 == 0 ? a : point(random);
            for (int dims = 2; dims <= 3; dims++) {
                assertThat(Segments.distanceMm(p, a, b, dims)).isEqualTo(oldControllerDistance(p, a, b, dims));
            }
            assertThat(Segments.planarDistanceMm(p.x(), p.y(), a.x(), a.y(), b.x(), b.y()))
                    .isEqualTo(oldControllerDistance(p, a, b, 2));
        }
    }

    private static ItemPosition point(RandomSource random) {
        // Whole millimetres now and then, so that zeros and exact projections occur.
        if (random.chance(0.3)) {
            return new ItemPosition(random.nextInt(5) - 2, random.nextInt(5) - 2, random.nextInt(3));
        }
        return new ItemPosition(random.nextDouble(-5000, 5000), random.nextDouble(-5000, 5000),
                random.nextDouble(0, 3000));
    }

    private static double oldControllerDistance(ItemPosition p, ItemPosition a, ItemPosition b, int dims) {
        double ex = b.x() - a.x();
        double ey = b.y() - a.y();
        double ez = dims == 2 ? 0 : b.z() - a.z();
        double lengthSquared = ex * ex + ey * ey + ez * ez;
        double t = 0;
        if (lengthSquared > 0) {
            t = ((p.x() - a.x()) * ex + (p.y() - a.y()) * ey + (dims == 2 ? 0 : (p.z() - a.z()) * ez)) / lengthSquared;
            t = Math.max(0, Math.min(1, t));
        }
        double dx = p.x() - (a.x() + t * ex);
        double dy = p.y() - (a.y() + t * ey);
        double dz = dims == 2 ? 0 : p.z() - (a.z() + t * ez);
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }
}
