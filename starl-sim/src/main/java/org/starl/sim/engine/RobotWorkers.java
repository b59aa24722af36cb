package org.starl.sim.engine;

import java.util.Queue;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.concurrent.Executor;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicReference;
import java.util.concurrent.locks.LockSupport;
import java.util.function.IntConsumer;

/**
 * The threads that run robots side by side for a window of virtual time, and compute their plans
 * in between: the calling thread and {@code threads - 1} workers. The workers take a window's
 * robots in small chunks from a shared counter, so that a robot busy planning does not hold the
 * others up; a worker with no robots to run computes the plans handed to {@link #execute}. Both
 * on the same threads, not plans on threads of their own: there each waiting window held a core
 * its robots' plans needed, and a robot that needed a plan often waited for a thread the system
 * had paused. With one thread it runs the robots in id order on the calling thread, computes each
 * plan when handed it, and starts no thread at all.
 *
 * <p>Each call of {@link #forEachRobot} returns only when every robot has run, and everything a
 * robot did is then visible to the caller (and to whichever thread runs it next): the count of
 * the window's robots yet to run, and the volatile window, order them. A worker still computing a
 * plan when a window starts joins it when the plan is done, if robots are left; the window does
 * not wait for it.
 */
final class RobotWorkers implements Executor, AutoCloseable {
    /**
     * How long a thread waiting for work or for the others spins before it parks, in spins (some
     * microseconds): long enough to catch the next window after a short merge, short enough to
     * leave the core to the other threads.
     */
    private static final int SPINS = 200;

    private final int threads;
    private final Thread[] workers;
    /** Spin only when each thread can have a core of its own; else park at once. */
    private final int spins;
    /** The plans handed over and not yet begun, first handed first. */
    private final Queue<Runnable> plans = new ConcurrentLinkedQueue<>();
    /** The window being run or last run; null before the first. */
    private volatile Window window;
    private volatile boolean closed;
    /** Set and read by the calling thread alone. */
    private boolean sharing = true;
    /** What escaped a plan handed over, until a call of {@link #forEachRobot} throws it. */
    private final AtomicReference<Throwable> planFailure = new AtomicReference<>();

    RobotWorkers(int threads) {
        if (threads < 1) {
            throw new IllegalArgumentException("threads must be at least 1, was " + threads);
        }
        this.threads = threads;
        this.spins = threads <= Runtime.getRuntime().availableProcessors() ? SPINS : 0;
        this.workers = new Thread[threads - 1];
        for (int i = 0; i < workers.length; i++) {
            workers[i] = new Thread(this::work, "starl-sim-robots-" + (i + 1));
            workers[i].setDaemon(true);
            workers[i].start();
        }
    }

    /**
     * Runs {@code task} for every robot id from 0 to {@code count - 1}, spread over the threads.
     * If any throws, the exception of the lowest robot id is rethrown here, as a run on one
     * thread would have thrown it.
     */
    void forEachRobot(int count, IntConsumer robotTask) {
        rethrow(planFailure.getAndSet(null));
        if (alone()) {
            for (int robot = 0; robot < count; robot++) {
                robotTask.accept(robot);
            }
            return;
        }
        Window run = new Window(robotTask, count, Math.max(1, count / (threads * 8)), Thread.currentThread());
        window = run;
        for (Thread worker : workers) {
            LockSupport.unpark(worker);
        }
        run.runChunks();
        for (int spin = 0; run.unfinishedRobots.get() > 0; spin++) {
            if (spin < spins) {
                Thread.onSpinWait();
            } else {
                LockSupport.park(this);
            }
        }
        rethrow(run.failure);
    }

    private static void rethrow(Throwable failed) {
        if (failed instanceof RuntimeException runtime) {
            throw runtime;
        }
        if (failed instanceof Error error) {
            throw error;
        }
        if (failed != null) {
            throw new IllegalStateException(failed);
        }
    }

    /**
     * Hands over a plan, to be computed by a worker with no robots to run; with no worker, at once
     * on this thread. What the plan throws is thrown by the next call of {@link #forEachRobot}.
     */
    @Override
    public void execute(Runnable plan) {
        if (workers.length == 0) {
            plan.run();
            return;
        }
        plans.add(plan);
        for (Thread worker : workers) {
            LockSupport.unpark(worker);
        }
    }

    /**
     * True if the calling thread is the only one, or sharing is off: {@link #forEachRobot} then
     * runs the robots on it in id order.
     */
    boolean alone() {
        return workers.length == 0 || !sharing;
    }

    /**
     * Turns sharing on (the default) or off: off, every call runs on the calling thread alone and
     * the workers only compute plans, until it is on again. Call it between calls of
     * {@link #forEachRobot}.
     */
    void share(boolean on) {
        sharing = on;
    }

    private void work() {
        Window seen = null;
        for (int spin = 0; !closed; spin++) {
            Window current = window;
            if (current != seen) {
                seen = current;
                current.runChunks();
                spin = 0;
                continue;
            }
            Runnable plan = plans.poll();
            if (plan != null) {
                try {
                    plan.run();
                } catch (Throwable t) {
                    planFailure.compareAndSet(null, t);
                }
                spin = 0;
            } else if (spin < spins) {
                Thread.onSpinWait();
            } else {
                LockSupport.park(this);
            }
        }
    }

    /** Stops the workers; they are daemons, so a run that never closes them does not keep the JVM up. */
    @Override
    public void close() {
        closed = true;
        for (Thread worker : workers) {
            LockSupport.unpark(worker);
        }
    }

    /** One call of {@link #forEachRobot}: its robots, handed out in chunks, and the count of those yet to run. */
    private static final class Window {
        private final IntConsumer robotTask;
        private final int robots;
        private final int chunk;
        private final Thread caller;
        private final AtomicInteger nextRobot = new AtomicInteger();
        private final AtomicInteger unfinishedRobots;
        /** The failure of the lowest robot id, and that id. */
        private Throwable failure;
        private int failedRobot = Integer.MAX_VALUE;

        Window(IntConsumer robotTask, int robots, int chunk, Thread caller) {
            this.robotTask = robotTask;
            this.robots = robots;
            this.chunk = chunk;
            this.caller = caller;
            this.unfinishedRobots = new AtomicInteger(robots);
        }

        /** Runs chunks of robots until none is left; whoever runs the last wakes the caller. */
        void runChunks() {
            for (int start = nextRobot.getAndAdd(chunk); start < robots; start = nextRobot.getAndAdd(chunk)) {
                int end = Math.min(robots, start + chunk);
                for (int robot = start; robot < end; robot++) {
                    try {
                        robotTask.accept(robot);
                    } catch (Throwable t) {
                        failed(robot, t);
                    }
                }
                if (unfinishedRobots.addAndGet(start - end) == 0 && Thread.currentThread() != caller) {
                    LockSupport.unpark(caller);
                }
            }
        }

        private synchronized void failed(int robot, Throwable t) {
            if (robot < failedRobot) {
                failedRobot = robot;
                failure = t;
            }
        }
    }
}
