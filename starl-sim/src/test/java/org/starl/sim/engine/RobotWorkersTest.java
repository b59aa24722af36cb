package org.starl.sim.engine;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.concurrent.atomic.AtomicIntegerArray;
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

    @ParameterizedTest(name = "{0} threads")
    @ValueSource(ints = {0, -1})
    void fewerThanOneThreadIsRefused(int threads) {
        assertThatThrownBy(() -> new RobotWorkers(threads)).isInstanceOf(IllegalArgumentException.class)
                .hasMessage("threads must be at least 1, was " + threads);
    }
}
