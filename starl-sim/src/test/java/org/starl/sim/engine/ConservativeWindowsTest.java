package org.starl.sim.engine;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.starl.runtime.time.ManualClock;

class ConservativeWindowsTest {
    private final ManualClock world = new ManualClock();
    private final ManualClock[] robots = {new ManualClock(), new ManualClock()};
    private final long[] due = {Long.MAX_VALUE, Long.MAX_VALUE};
    private final RobotClock[] clocks = {new RobotClock(robots[0], due, 0), new RobotClock(robots[1], due, 1)};
    private final List<String> log = new ArrayList<>();

    private void robotEvent(int robot, long atMicros) {
        clocks[robot].schedule(atMicros, () -> log.add("robot " + robot + " at " + robots[robot].nowMicros()));
    }

    @Test
    void windowsStopBeforeTheWorldsNextEventWhichRunsBeforeTheRobotsAtItsInstant() {
        List<Long> merges = new ArrayList<>();
        world.schedule(100, () -> log.add("world at " + world.nowMicros()));
        robotEvent(0, 100);
        robotEvent(1, 50);
        robotEvent(0, 99);
        ConservativeWindows windows = new ConservativeWindows(world, robots, due, 1_000, new RobotWorkers(1),
                () -> merges.add(robots[0].nowMicros()));
        windows.advanceTo(200);
        // Within a window each robot runs on its own (here, on one thread, in id order): the merge orders what they wrote.
        assertThat(log).containsExactly("robot 0 at 99", "robot 1 at 50", "world at 100", "robot 0 at 100");
        assertThat(world.nowMicros()).isEqualTo(200);
        assertThat(merges).as("one window up to the world's event, one after it").hasSize(2);
    }

    @Test
    void upToTheWorldsEventTheRobotsAtItsInstantWaitAndShareTheNextWindow() {
        List<String> windowsSeen = new ArrayList<>();
        world.schedule(100, () -> log.add("world at " + world.nowMicros()));
        robotEvent(0, 40);
        robotEvent(0, 100);
        robotEvent(1, 100);
        robotEvent(1, 150);
        ConservativeWindows windows = new ConservativeWindows(world, robots, due, 1_000, new RobotWorkers(1),
                () -> windowsSeen.add(log.size() + " events"));
        windows.advanceToWorldAt(100);
        assertThat(log).containsExactly("robot 0 at 40", "world at 100");
        assertThat(world.nowMicros()).isEqualTo(100);
        windows.advanceTo(200);
        assertThat(log).containsExactly("robot 0 at 40", "world at 100", "robot 0 at 100", "robot 1 at 100",
                "robot 1 at 150");
        // Before the world's event, then one window for the instant and after it: not one for the instant alone.
        assertThat(windowsSeen).containsExactly("1 events", "5 events");
    }

    @Test
    void aWindowIsNoLongerThanTheShortestDelay() {
        List<String> windowsSeen = new ArrayList<>();
        robotEvent(0, 0);
        robotEvent(1, 250);
        robotEvent(0, 1_200);
        ConservativeWindows windows = new ConservativeWindows(world, robots, due, 1_000, new RobotWorkers(2),
                () -> windowsSeen.add(log.size() + " events"));
        windows.advanceTo(5_000);
        // [0, 1000) runs the first two; [1200, 2200) the third.
        assertThat(windowsSeen).containsExactly("2 events", "3 events");
    }

    @Test
    void withNoDelayAWindowIsRunAgainWhileWhatWasSentInItIsDueInIt() {
        // Robot 0's event at 10 sends robot 1 a message due at once: the merge hands it over.
        clocks[0].schedule(10, () -> log.add("robot 0 sends at 10"));
        int[] merges = {0};
        ConservativeWindows windows = new ConservativeWindows(world, robots, due, 0, new RobotWorkers(1), () -> {
            if (merges[0]++ == 0) {
                clocks[1].schedule(10 - robots[1].nowMicros(), () -> log.add("robot 1 gets it at "
                        + robots[1].nowMicros()));
            }
        });
        windows.advanceTo(20);
        assertThat(log).containsExactly("robot 0 sends at 10", "robot 1 gets it at 10");
        assertThat(merges[0]).isEqualTo(2);
    }
}
