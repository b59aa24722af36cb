package org.starl.runtime.time;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicReference;
import org.junit.jupiter.api.Test;

class WallClockTest {

    @Test
    void runsTasksOneAtATimeOnItsOwnThread() throws InterruptedException {
        List<String> threads = new CopyOnWriteArrayList<>();
        CountDownLatch ran = new CountDownLatch(3);
        try (WallClock clock = new WallClock("starl-test-robot", e -> { })) {
            for (int i = 0; i < 3; i++) {
                clock.execute(() -> {
                    threads.add(Thread.currentThread().getName());
                    ran.countDown();
                });
            }
            assertThat(ran.await(5, TimeUnit.SECONDS)).isTrue();
        }
        assertThat(threads).containsOnly("starl-test-robot").hasSize(3);
    }

    @Test
    void periodicTaskKeepsRunningAfterATaskThrows() throws InterruptedException {
        AtomicReference<Throwable> reported = new AtomicReference<>();
        CountDownLatch runs = new CountDownLatch(3);
        try (WallClock clock = new WallClock("starl-test-robot", reported::set)) {
            clock.schedulePeriodic(0, 2_000, () -> {
                runs.countDown();
                throw new IllegalStateException("boom");
            });
            assertThat(runs.await(5, TimeUnit.SECONDS)).isTrue();
        }
        assertThat(reported.get()).hasMessage("boom");
    }

    @Test
    void timeIsCloseToTheUnixEpochAndNeverGoesBack() {
        try (WallClock clock = new WallClock("starl-test-robot", e -> { })) {
            long first = clock.nowMicros();
            long second = clock.nowMicros();
            assertThat(second).isGreaterThanOrEqualTo(first);
            // Later than 2020-01-01 in microseconds: the epoch is Unix time, as HLC timestamps need.
            assertThat(first).isGreaterThan(1_577_836_800_000_000L);
        }
    }
}
