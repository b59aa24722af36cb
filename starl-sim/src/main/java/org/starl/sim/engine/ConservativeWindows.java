package org.starl.sim.engine;

import org.starl.runtime.time.ManualClock;

/**
 * The run's events in conservative windows: the world's own events (physics steps, faults, the
 * stop rule) on one queue, and each robot's events (its sensing, program, controller, planner
 * and the datagrams delivered to it) on a queue of its own. Robots affect each other only
 * through the radio, whose shortest delay is the lookahead, and through the world, which moves
 * only at its own events; so between two world events, and for no longer than the lookahead,
 * every robot can run on its own, side by side on {@link RobotWorkers}. After each window the
 * {@code merge} step hands on what crossed between robots (held sends, trace lines) in an order
 * that does not depend on the threads.
 *
 * <p>At one instant the world's events run before the robots'. A radio with no delay at all
 * (lookahead 0) runs windows of one microsecond, and runs a window again as long as datagrams
 * sent in it are due within it.
 */
final class ConservativeWindows {
    private final ManualClock world;
    private final ManualClock[] robots;
    /**
     * When each robot is next due, by id: never later than its queue's earliest event (each
     * {@link RobotClock} lowers its entry as it schedules), and exact after the robot ran. A
     * scan of this array costs far less than a look into every queue of a team of thousands.
     */
    private final long[] nextDueMicros;
    /** How far past the earliest robot event a window may reach: at least 1 µs. */
    private final long lookaheadMicros;
    private final RobotWorkers workers;
    private final Runnable merge;
    /** The robots with events in the window being run, by id. */
    private final int[] due;
    /** Told when each window starts and ends, to choose whether windows share their robots; or null. */
    private ThreadChoice choice;

    /**
     * @param nextDueMicros when each robot is next due, kept no later than its queue's earliest
     *                      event by whoever schedules on it
     */
    ConservativeWindows(ManualClock world, ManualClock[] robots, long[] nextDueMicros, long shortestDelayMicros,
                        RobotWorkers workers, Runnable merge) {
        this.world = world;
        this.robots = robots;
        this.nextDueMicros = nextDueMicros;
        this.lookaheadMicros = Math.max(1, shortestDelayMicros);
        this.workers = workers;
        this.merge = merge;
        this.due = new int[robots.length];
    }

    /** From now on, {@code threadChoice} chooses whether each window shares its robots among the threads. */
    void choose(ThreadChoice threadChoice) {
        this.choice = threadChoice;
    }

    /** Runs every event due at or before {@code targetMicros}, then sets the world's time to it. */
    void advanceTo(long targetMicros) {
        advance(targetMicros, targetMicros + 1);
    }

    /**
     * Runs every event due before {@code targetMicros} and the world's events at it, then sets
     * the world's time to it; the robots' events at that instant wait for the next call. A run
     * cut into slices so leaves them to the window after: a slice that ran them would end a
     * window there, and give them one of their own (every 50 ms, where a Create's periodic tasks
     * fall on the world's step), each waking the threads.
     */
    void advanceToWorldAt(long targetMicros) {
        advance(targetMicros, targetMicros);
    }

    /** Runs the world's events due by {@code worldLastMicros} and the robots' due before {@code robotsBeforeMicros}. */
    private void advance(long worldLastMicros, long robotsBeforeMicros) {
        while (true) {
            long worldDue = world.nextDueMicros();
            long robotDue = earliestRobotEvent();
            boolean worldFirst = worldDue <= robotDue;
            if (worldFirst ? worldDue > worldLastMicros : robotDue >= robotsBeforeMicros) {
                break;
            }
            if (worldFirst) {
                world.advanceTo(worldDue);
                continue;
            }
            // Exclusive: robots run their events before the window's end, the world's event at it comes next.
            long end = Math.min(Math.min(worldDue, robotDue + lookaheadMicros), robotsBeforeMicros);
            if (choice != null) {
                choice.windowStarting();
            }
            do {
                runRobotsTo(end - 1);
                merge.run();
            } while (earliestRobotEvent() < end);
            if (choice != null) {
                choice.windowEnded();
            }
        }
        world.advanceTo(worldLastMicros);
    }

    /**
     * Runs every robot with an event due by {@code lastMicros}; the others are not touched (their
     * clocks read a time only inside their own events, which is then the event's).
     */
    private void runRobotsTo(long lastMicros) {
        int count = 0;
        for (int robot = 0; robot < robots.length; robot++) {
            if (nextDueMicros[robot] <= lastMicros) {
                due[count++] = robot;
            }
        }
        if (count == 1 || workers.alone()) {
            // One robot, or no thread but this one: run here, without making the workers a task.
            for (int k = 0; k < count; k++) {
                runRobot(due[k], lastMicros);
            }
        } else if (count > 1) {
            workers.forEachRobot(count, k -> runRobot(due[k], lastMicros));
        }
    }

    /** On the robot's thread: only it writes its entry while the window runs. */
    private void runRobot(int robot, long lastMicros) {
        robots[robot].advanceTo(lastMicros);
        nextDueMicros[robot] = robots[robot].nextDueMicros();
    }

    private long earliestRobotEvent() {
        long earliest = Long.MAX_VALUE;
        for (long due : nextDueMicros) {
            earliest = Math.min(earliest, due);
        }
        return earliest;
    }
}
