package org.starl.sim.engine;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.awaitility.Awaitility.await;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;

import java.time.Duration;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicIntegerArray;
import java.util.concurrent.atomic.AtomicReference;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

class RobotWorkersTest {
    @ParameterizedTest(name = "{0} threads")
    @ValueSource(ints = {1, 2, 3, 8})
    void everyRobotRunsExactlyOnceACallWhateverTheThreads(int threads) {
        try (RobotWorkers workers = new RobotWorkers(threads)) {
            for (int robots : new int[] {0, 1, 5, 1_000}) {
                AtomicIntegerArray runs = new AtomicIntegerArray(Math.max(1, robots));
                for (int call = 0; call < 50; call++) {
                    workers.forEachRobot(robots, runs::incrementAndGet);
                }
                for (int robot = 0; robot < robots; robot++) {
                    assertThat(runs.get(robot)).as("robot %d of %d", robot, robots).isEqualTo(50);
                }
            }
        }
    }

    /**
     * Calls in quick succession and after pauses long enough for the workers to park, some with a
     * few slow robots and some with hundreds of quick ones: each robot runs once a call, and what
     * it wrote, on whichever thread, is seen by the caller when the call returns.
     */
    @ParameterizedTest(name = "{0} threads")
    @ValueSource(ints = {2, 3, 8})
    void whatEveryRobotDidIsSeenByTheCallerWhetherTheWorkersSpunOrParked(int threads) throws InterruptedException {
        int most = 600;
        int[] lastCall = new int[most];
        int[] runs = new int[most];
        try (RobotWorkers workers = new RobotWorkers(threads)) {
            for (int call = 1; call <= 2_000; call++) {
                int robots = call % 7 == 0 ? most : call % 5;
                int thisCall = call;
                workers.forEachRobot(robots, robot -> {
                    busy(robot);
                    lastCall[robot] = thisCall;
                    runs[robot]++;
                });
                for (int robot = 0; robot < robots; robot++) {
                    assertThat(lastCall[robot]).as("robot %d in call %d", robot, call).isEqualTo(call);
                }
                if (call % 10 == 0) {
                    Thread.sleep(1);
                }
            }
            // Robot 0 ran in every call but those of no robot (call % 5 == 0 and not % 7).
            int callsWithRobots = 2_000 - 2_000 / 5 + 2_000 / 35;
            assertThat(runs[0]).isEqualTo(callsWithRobots);
            assertThat(runs[most - 1]).isEqualTo(2_000 / 7);
        }
    }

    /** Some microseconds of work for the first robots, so that a thread may still be at a robot when another finishes. */
    private static void busy(int robot) {
        if (robot < 4) {
            long until = System.nanoTime() + 20_000;
            while (System.nanoTime() < until) {
                Thread.onSpinWait();
            }
        }
    }

    @ParameterizedTest(name = "{0} threads")
    @ValueSource(ints = {1, 2, 8})
    void theFailureOfTheLowestRobotIdIsRethrownAsOneThreadWouldHaveThrownIt(int threads) {
        try (RobotWorkers workers = new RobotWorkers(threads)) {
            assertThatThrownBy(() -> workers.forEachRobot(100, robot -> {
                if (robot % 30 == 17) {
                    throw new IllegalStateException("robot " + robot + " failed");
                }
            })).isInstanceOf(IllegalStateException.class).hasMessage("robot 17 failed");
            // The workers live on after a failure.
            AtomicIntegerArray runs = new AtomicIntegerArray(10);
            workers.forEachRobot(10, runs::incrementAndGet);
            assertThat(runs.get(9)).isEqualTo(1);
        }
    }

    @Test
    void withOneThreadAPlanHandedOverIsComputedAtOnceOnTheCaller() {
        try (RobotWorkers workers = new RobotWorkers(1)) {
            AtomicReference<Thread> computedOn = new AtomicReference<>();
            workers.execute(() -> computedOn.set(Thread.currentThread()));
            assertThat(computedOn).hasValue(Thread.currentThread());
        }
    }

    @Test
    void aPlanHandedOverIsComputedOnAWorker() throws InterruptedException {
        try (RobotWorkers workers = new RobotWorkers(2)) {
            AtomicReference<Thread> computedOn = new AtomicReference<>();
            CountDownLatch computed = new CountDownLatch(1);
            workers.execute(() -> {
                computedOn.set(Thread.currentThread());
                computed.countDown();
            });
            assertThat(computed.await(10, TimeUnit.SECONDS)).isTrue();
            assertThat(computedOn.get().getName()).isEqualTo("starl-sim-robots-1");
        }
    }

    /** A worker busy with a long plan leaves the window's robots to the caller, which does not wait for it. */
    @Test
    void aWindowDoesNotWaitForAWorkerBusyWithAPlan() throws InterruptedException {
        try (RobotWorkers workers = new RobotWorkers(2)) {
            CountDownLatch planBegun = new CountDownLatch(1);
            CountDownLatch planMayEnd = new CountDownLatch(1);
            workers.execute(() -> {
                planBegun.countDown();
                awaitQuietly(planMayEnd);
            });
            assertThat(planBegun.await(10, TimeUnit.SECONDS)).isTrue();
            AtomicIntegerArray runs = new AtomicIntegerArray(100);

            assertTimeoutPreemptively(Duration.ofSeconds(10), () -> workers.forEachRobot(100, runs::incrementAndGet));

            for (int robot = 0; robot < 100; robot++) {
                assertThat(runs.get(robot)).as("robot %d", robot).isEqualTo(1);
            }
            planMayEnd.countDown();
        }
    }

    @Test
    void whatEscapesAPlanIsThrownByTheNextCall() throws InterruptedException {
        try (RobotWorkers workers = new RobotWorkers(2)) {
            CountDownLatch thrown = new CountDownLatch(1);
            workers.execute(() -> {
                thrown.countDown();
                throw new IllegalStateException("plan failed");
            });
            assertThat(thrown.await(10, TimeUnit.SECONDS)).isTrue();
            // The worker records the failure after the plan's last statement; give it the moment it needs.
            await().atMost(Duration.ofSeconds(10)).untilAsserted(() -> assertThatThrownBy(
                    () -> workers.forEachRobot(3, robot -> { })).hasMessage("plan failed"));
            AtomicIntegerArray runs = new AtomicIntegerArray(3);
            workers.forEachRobot(3, runs::incrementAndGet);
            assertThat(runs.get(2)).isEqualTo(1);
        }
    }

    private static void awaitQuietly(CountDownLatch latch) {
        try {
            latch.await();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    @ParameterizedTest(name = "{0} threads")
    @ValueSource(ints = {0, -1})
    void fewerThanOneThreadIsRefused(int threads) {
        assertThatThrownBy(() -> new RobotWorkers(threads)).isInstanceOf(IllegalArgumentException.class)
                .hasMessage("threads must be at least 1, was " + threads);
    }
}
