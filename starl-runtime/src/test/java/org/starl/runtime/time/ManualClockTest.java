package org.starl.runtime.time;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class ManualClockTest {

    @Test
    void runsTasksInDueTimeThenSchedulingOrder() {
        ManualClock clock = new ManualClock();
        List<String> ran = new ArrayList<>();
        clock.schedule(300, () -> ran.add("c@" + clock.nowMicros()));
        clock.schedule(100, () -> ran.add("a@" + clock.nowMicros()));
        clock.schedule(100, () -> ran.add("b@" + clock.nowMicros()));
        clock.advanceTo(1000);
        assertThat(ran).containsExactly("a@100", "b@100", "c@300");
        assertThat(clock.nowMicros()).isEqualTo(1000);
    }

    @Test
    void periodicTaskRunsEveryPeriodUntilCancelled() {
        ManualClock clock = new ManualClock();
        List<Long> times = new ArrayList<>();
        Clock.TaskHandle handle = clock.schedulePeriodic(50, 100, () -> times.add(clock.nowMicros()));
        clock.advanceTo(360);
        handle.cancel();
        clock.advanceTo(1000);
        assertThat(times).containsExactly(50L, 150L, 250L, 350L);
        assertThat(handle.isCancelled()).isTrue();
    }

    @Test
    void aPeriodicTaskTakesItsPlaceAfterWhatWasScheduledBeforeItsLastRun() {
        ManualClock clock = new ManualClock();
        List<String> ran = new ArrayList<>();
        clock.schedule(100, () -> ran.add("early one-shot at " + clock.nowMicros()));
        clock.schedulePeriodic(0, 100, () -> {
            ran.add("periodic at " + clock.nowMicros());
            if (clock.nowMicros() == 0) {
                clock.schedule(100, () -> ran.add("one-shot it scheduled at " + clock.nowMicros()));
            }
        });
        clock.advanceTo(200);
        // At 100: the one-shot scheduled first, then the periodic task (queued again as it ran at 0,
        // before its run scheduled the other), then what its run scheduled.
        assertThat(ran).containsExactly("periodic at 0", "early one-shot at 100", "periodic at 100",
                "one-shot it scheduled at 100", "periodic at 200");
    }

    @Test
    void aTaskScheduledByATaskRunsInTheSameAdvanceWhenDue() {
        ManualClock clock = new ManualClock();
        List<Long> times = new ArrayList<>();
        clock.schedule(10, () -> clock.schedule(5, () -> times.add(clock.nowMicros())));
        clock.advanceBy(20);
        assertThat(times).containsExactly(15L);
    }

    @Test
    void cancelledOneShotNeverRuns() {
        ManualClock clock = new ManualClock();
        List<String> ran = new ArrayList<>();
        clock.schedule(10, () -> ran.add("x")).cancel();
        clock.advanceBy(100);
        assertThat(ran).isEmpty();
        assertThat(clock.runNext()).isFalse();
    }

    @Test
    void convertsBetweenSecondsAndMicros() {
        assertThat(Clock.micros(0.1)).isEqualTo(100_000);
        assertThat(Clock.seconds(2_500_000)).isEqualTo(2.5);
    }

    @Test
    void nextDueIsTheEarliestTaskStillToRunSkippingCancelledOnes() {
        ManualClock clock = new ManualClock();
        assertThat(clock.nextDueMicros()).isEqualTo(Long.MAX_VALUE);
        Clock.TaskHandle first = clock.schedule(10, () -> { });
        clock.schedulePeriodic(30, 100, () -> { });
        assertThat(clock.nextDueMicros()).isEqualTo(10);
        first.cancel();
        assertThat(clock.nextDueMicros()).isEqualTo(30);
        clock.advanceTo(30);
        assertThat(clock.nextDueMicros()).as("the periodic task's next run").isEqualTo(130);
    }
}
