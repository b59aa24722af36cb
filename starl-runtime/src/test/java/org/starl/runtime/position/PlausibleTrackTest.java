package org.starl.runtime.position;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.platform.PlatformParameters;
import org.starl.runtime.position.PlausibleTrack.Verdict;

class PlausibleTrackTest {
    /** 1000 mm/s and 50 mm of jitter; fresh after 500 ms. */
    private final FixPlausibility plausibility = new FixPlausibility(1000, 50, 500_000);

    private static ItemPosition at(double x, double y, double z) {
        return new ItemPosition(x, y, z);
    }

    @Test
    void theLimitIsSpeedTimesTimePlusJitter() {
        assertThat(plausibility.allows(50, 0)).isTrue();
        assertThat(plausibility.allows(50.001, 0)).isFalse();
        assertThat(plausibility.allows(150, 100_000)).isTrue();
        assertThat(plausibility.allows(150.001, 100_000)).isFalse();
        assertThat(plausibility.allows(50, -1_000)).as("a clock that steps back counts as no time").isTrue();
        assertThat(plausibility.allows(1e12, 500_001)).as("past the gap anything goes").isTrue();
        assertThat(plausibility.allows(Double.POSITIVE_INFINITY, 400_000)).isFalse();
        assertThat(plausibility.allows(Double.NaN, 400_000)).isFalse();
    }

    @Test
    void thePlatformsLimitIsTwiceItsTopSpeedAndOtherBodiesMayRun() {
        PlatformParameters create = new PlatformParameters(50, 1.0, 165, 2, 0.1, 0.05, 0.05, 500, 100);
        FixPlausibility robot = FixPlausibility.forPlatform(create, 500_000);
        assertThat(robot.maxSpeedMmPerS()).isEqualTo(1000);
        assertThat(robot.jitterMm()).isEqualTo(FixPlausibility.DEFAULT_JITTER_MM);
        assertThat(robot.freshAfterMicros()).isEqualTo(500_000);
        assertThat(robot.forOtherBodies().maxSpeedMmPerS()).isEqualTo(3000);
        assertThat(robot.withMaxSpeed(5000).forOtherBodies().maxSpeedMmPerS()).isEqualTo(5000);
        assertThatThrownBy(() -> new FixPlausibility(0, 50, 1)).hasMessageContaining("maxSpeedMmPerS");
        assertThatThrownBy(() -> new FixPlausibility(1, -1, 1)).hasMessageContaining("jitterMm");
        assertThatThrownBy(() -> new FixPlausibility(1, 1, 0)).hasMessageContaining("freshAfterMicros");
    }

    @Test
    void theFirstFixIsBelievedAndATeleportIsDroppedWithoutMovingTheReference() {
        PlausibleTrack track = new PlausibleTrack(plausibility);
        assertThat(track.hasFix()).isFalse();
        assertThat(track.offer(at(1000, 1000, 0), 0)).isEqualTo(Verdict.FRESH);
        assertThat(track.offer(at(1020, 1000, 0), 20_000)).isEqualTo(Verdict.ACCEPTED);
        assertThat(track.offer(at(5000, 1000, 0), 40_000)).isEqualTo(Verdict.IMPLAUSIBLE);
        // Judged against the fix at 20 ms, not the teleport: 40 mm in 40 ms.
        assertThat(track.offer(at(1060, 1000, 0), 60_000)).isEqualTo(Verdict.ACCEPTED);
        assertThat(track.lastMicros()).isEqualTo(60_000);
        assertThat(track.implausible()).isEqualTo(1);
    }

    @Test
    void heightCountsForADrone() {
        PlausibleTrack track = new PlausibleTrack(plausibility);
        track.offer(at(0, 0, 0), 0);
        assertThat(track.offer(at(0, 0, 200), 100_000)).isEqualTo(Verdict.IMPLAUSIBLE);
        assertThat(track.offer(at(0, 0, 140), 100_000)).isEqualTo(Verdict.ACCEPTED);
    }

    @Test
    void afterALongGapTheNextFixIsBelievedAfresh() {
        PlausibleTrack track = new PlausibleTrack(plausibility);
        track.offer(at(1000, 1000, 0), 0);
        assertThat(track.offer(at(3000, 1000, 0), 400_000)).isEqualTo(Verdict.IMPLAUSIBLE);
        assertThat(track.offer(at(3000, 1000, 0), 500_000)).isEqualTo(Verdict.IMPLAUSIBLE);
        assertThat(track.offer(at(3000, 1000, 0), 500_001)).isEqualTo(Verdict.FRESH);
        assertThat(track.offer(at(3010, 1000, 0), 520_000)).isEqualTo(Verdict.ACCEPTED);
        assertThat(track.implausible()).isEqualTo(2);
    }

    @Test
    void aBodyMovingSlowerThanTheLimitIsNeverDropped() {
        PlausibleTrack track = new PlausibleTrack(plausibility);
        // 900 mm/s at 50 Hz, with ±20 mm of noise alternating: each step is 18 + 40 mm in 20 ms, within 20 + 50.
        for (int i = 0; i < 500; i++) {
            double noise = i % 2 == 0 ? 20 : -20;
            assertThat(track.offer(at(900 * i * 0.02 + noise, 0, 0), i * 20_000L).accepted()).as("fix %d", i)
                    .isTrue();
        }
        assertThat(track.implausible()).isZero();
    }
}
