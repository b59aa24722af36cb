package org.starl.runtime.geom;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;
import org.starl.runtime.random.RandomSource;

class AnglesTest {

    @Test
    void anAngleInRangeIsKeptToTheBit() {
        assertThat(Angles.wrapRad(Math.PI)).isEqualTo(Math.PI);
        assertThat(Angles.wrapRad(-Math.PI + 1e-12)).isEqualTo(-Math.PI + 1e-12);
        assertThat(Angles.wrapRad(0.1)).isEqualTo(0.1);
        // atan2(sin, cos) moves many angles by an ulp: a heading must stay what the model made it.
        int movedByAtan2 = 0;
        for (int k = -314; k <= 314; k++) {
            double angle = k / 100.0;
            assertThat(Angles.wrapRad(angle)).isEqualTo(angle);
            if (Math.atan2(Math.sin(angle), Math.cos(angle)) != angle) {
                movedByAtan2++;
            }
        }
        assertThat(movedByAtan2).isPositive();
    }

    @Test
    void anAngleOutOfRangeComesIntoIt() {
        assertThat(Angles.wrapRad(3 * Math.PI / 2)).isCloseTo(-Math.PI / 2, within(1e-12));
        // atan2 rounds: -π, just out of range, comes back as -π itself (so it always has).
        assertThat(Angles.wrapRad(-Math.PI)).isEqualTo(-Math.PI);
        assertThat(Angles.wrapRad(10 * Math.PI + 0.5)).isCloseTo(0.5, within(1e-9));
        assertThat(Angles.wrapRad(Double.NaN)).isNaN();
    }

    @Test
    void wrapByTurnsIsTheStepsTheCornerFanTook() {
        RandomSource random = RandomSource.seeded(11);
        for (int i = 0; i < 10_000; i++) {
            double from = Math.atan2(random.nextDouble(-1, 1), random.nextDouble(-1, 1));
            double to = Math.atan2(random.nextDouble(-1, 1), random.nextDouble(-1, 1));
            double sweep = to - from;
            double expected = sweep;
            while (expected < 0) {
                expected += 2 * Math.PI;
            }
            while (expected > Math.PI) {
                expected -= 2 * Math.PI;
            }
            assertThat(Angles.wrapByTurnsRad(sweep)).isEqualTo(expected);
            assertThat(expected).isGreaterThan(-Math.PI).isLessThanOrEqualTo(Math.PI);
        }
    }

    @Test
    void wrapByTurnsEndsForAnyArgument() {
        assertThat(Angles.wrapByTurnsRad(-Math.PI)).isEqualTo(-Math.PI + 2 * Math.PI);
        assertThat(Angles.wrapByTurnsRad(1e300)).isBetween(-Math.PI, Math.PI);
        assertThat(Angles.wrapByTurnsRad(Double.POSITIVE_INFINITY)).isNaN();
        assertThat(Angles.wrapByTurnsRad(Double.NaN)).isNaN();
    }
}
