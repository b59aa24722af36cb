package org.starl.runtime.time;

/**
 * Time and tasks for one robot: the wall clock with threads on hardware, the virtual clock
 * of the event queue in the simulator.
 *
 * <p>A clock is also the robot's executor: its tasks run one at a time, never concurrently,
 * in the order of their due times (ties in the order they were scheduled). Everything that
 * touches a robot's variables (program loop, controller, shared memory, received messages)
 * runs as a task of its clock, so none of it needs locks, and one iteration of the program
 * loop sees one consistent snapshot. Work that must not stall the loop (path planning on a
 * robot) runs elsewhere and hands its result back with {@link #execute(Runnable)}.
 */
public interface Clock {

    /** Microseconds since this clock's epoch: the Unix epoch on hardware, the start of the run in simulation. */
    long nowMicros();

    /** Runs {@code task} once, {@code delayMicros} from now (0 = as soon as possible, after tasks already due). */
    TaskHandle schedule(long delayMicros, Runnable task);

    /**
     * Runs {@code task} every {@code periodMicros}, first after {@code initialDelayMicros}.
     * A task that overruns its period delays the next run; runs are never concurrent.
     */
    TaskHandle schedulePeriodic(long initialDelayMicros, long periodMicros, Runnable task);

    /** Runs {@code task} as soon as possible. Safe to call from any thread. */
    default TaskHandle execute(Runnable task) {
        return schedule(0, task);
    }

    /** A scheduled task; cancelling it prevents runs that have not started. */
    interface TaskHandle {
        /** Cancels the task. Cancelling twice, or after a one-shot task ran, does nothing. */
        void cancel();

        /** True once {@link #cancel()} has been called. */
        boolean isCancelled();
    }

    /** Converts seconds to microseconds, rounding to the nearest microsecond. */
    static long micros(double seconds) {
        return Math.round(seconds * 1_000_000.0);
    }

    /** Converts microseconds to seconds. */
    static double seconds(long micros) {
        return micros / 1_000_000.0;
    }
}
