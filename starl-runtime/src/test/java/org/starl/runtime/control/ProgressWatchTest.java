package org.starl.runtime.control;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

class ProgressWatchTest {
    private static final long SECOND = 1_000_000;

    @Test
    void aRobotThatGetsNoNearerIsJammedAfterASecondAndAHalfAndStuckAfterItsStuckTime() {
        ProgressWatch watch = new ProgressWatch(50, 8 * SECOND);
        watch.restart(0);
        for (long t = 0; t <= 10 * SECOND; t += SECOND / 10) {
            // Wobbling by less than the step: no progress.
            watch.observe(t, 2000 - (t / (SECOND / 10)) % 2 * 30, false, false);
            assertThat(watch.jammed(t)).isEqualTo(t >= 3 * SECOND / 2);
            assertThat(watch.stuck(t)).isEqualTo(t >= 8 * SECOND);
        }
    }

    @Test
    void progressByAStepRestartsBothClocks() {
        ProgressWatch watch = new ProgressWatch(50, 8 * SECOND);
        watch.restart(0);
        watch.observe(0, 2000, false, false);
        watch.observe(7 * SECOND, 1940, false, false);
        assertThat(watch.jammed(8 * SECOND)).isFalse();
        assertThat(watch.stuck(14 * SECOND)).isFalse();
        assertThat(watch.stuck(15 * SECOND)).isTrue();
    }

    @Test
    void makingWayKeepsARobotFromBeingStuckButNotFromBeingJammed() {
        ProgressWatch watch = new ProgressWatch(50, 8 * SECOND);
        watch.restart(0);
        watch.observe(0, 2000, false, false);
        for (long t = SECOND; t <= 20 * SECOND; t += SECOND) {
            // Pushed back while it makes way: farther every second.
            watch.observe(t, 2000 + 100 * t / SECOND, true, false);
        }
        assertThat(watch.jammed(20 * SECOND)).isTrue();
        assertThat(watch.stuck(20 * SECOND)).isFalse();
        // Back on its way from where it was pushed to: that is progress.
        watch.observe(21 * SECOND, 4000 - 60, false, false);
        assertThat(watch.jammed(21 * SECOND)).isFalse();
    }

    @Test
    void aRobotWithinQdOfItsTargetIsNotStuck() {
        ProgressWatch watch = new ProgressWatch(50, 8 * SECOND);
        watch.restart(0);
        for (long t = 0; t <= 20 * SECOND; t += SECOND) {
            watch.observe(t, 30, false, true);
        }
        assertThat(watch.stuck(20 * SECOND)).isFalse();
    }
}
