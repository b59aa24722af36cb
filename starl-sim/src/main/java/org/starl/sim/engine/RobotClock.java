package org.starl.sim.engine;

import java.util.ArrayList;
import java.util.List;
import org.starl.runtime.time.Clock;
import org.starl.runtime.time.ManualClock;

/**
 * One robot's view of the simulation's single event queue: its tasks are events on the
 * shared virtual clock, and they stop running the moment the robot crashes.
 */
final class RobotClock implements Clock {
    private final ManualClock queue;
    private final List<TaskHandle> periodic = new ArrayList<>();
    private boolean crashed;

    RobotClock(ManualClock queue) {
        this.queue = queue;
    }

    @Override
    public long nowMicros() {
        return queue.nowMicros();
    }

    @Override
    public TaskHandle schedule(long delayMicros, Runnable task) {
        return queue.schedule(delayMicros, () -> {
            if (!crashed) {
                task.run();
            }
        });
    }

    @Override
    public TaskHandle schedulePeriodic(long initialDelayMicros, long periodMicros, Runnable task) {
        TaskHandle handle = queue.schedulePeriodic(initialDelayMicros, periodMicros, () -> {
            if (!crashed) {
                task.run();
            }
        });
        periodic.add(handle);
        return handle;
    }

    /** Stops every task of this robot for good. */
    void crash() {
        crashed = true;
        for (TaskHandle handle : periodic) {
            handle.cancel();
        }
        periodic.clear();
    }

    boolean isCrashed() {
        return crashed;
    }
}
