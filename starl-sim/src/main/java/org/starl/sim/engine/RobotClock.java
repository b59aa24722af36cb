package org.starl.sim.engine;

import java.util.ArrayList;
import java.util.List;
import org.starl.runtime.time.Clock;
import org.starl.runtime.time.ManualClock;

/**
 * One robot's clock in a simulation: its tasks are events of the robot's own queue, they stop
 * running the moment the robot crashes, and each one scheduled lowers the robot's entry in the
 * run's table of when each robot is next due ({@link ConservativeWindows} reads that table,
 * not every queue).
 */
final class RobotClock implements Clock {
    private final ManualClock queue;
    private final long[] nextDueMicros;
    private final int robot;
    private final List<TaskHandle> periodic = new ArrayList<>();
    private boolean crashed;

    /** The clock of robot {@code robot}, whose events are on {@code queue}; {@code nextDueMicros} by robot id. */
    RobotClock(ManualClock queue, long[] nextDueMicros, int robot) {
        this.queue = queue;
        this.nextDueMicros = nextDueMicros;
        this.robot = robot;
    }

    private void due(long delayMicros) {
        long due = queue.nowMicros() + Math.max(0, delayMicros);
        if (due < nextDueMicros[robot]) {
            nextDueMicros[robot] = due;
        }
    }

    @Override
    public long nowMicros() {
        return queue.nowMicros();
    }

    @Override
    public TaskHandle schedule(long delayMicros, Runnable task) {
        due(delayMicros);
        return queue.schedule(delayMicros, () -> {
            if (!crashed) {
                task.run();
            }
        });
    }

    @Override
    public TaskHandle schedulePeriodic(long initialDelayMicros, long periodMicros, Runnable task) {
        due(initialDelayMicros);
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
