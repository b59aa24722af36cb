package org.starl.sim.engine;

import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.locks.LockSupport;
import java.util.function.IntConsumer;

/**
 * The threads that run robots side by side for a window of virtual time: the calling thread
 * and {@code threads - 1} workers, which take robots in small chunks from a shared counter so
 * that a robot busy planning does not hold the others up. With one thread it runs the robots
 * in id order on the calling thread and starts no thread at all.
 *
 * <p>Each call of {@link #forEachRobot} returns only when every robot has run, and everything a
 * robot did is then visible to the caller (and to whichever thread runs it next): the counter
 * of unfinished workers and the volatile generation order them.
 */
final class RobotWorkers implements AutoCloseable {
    /**
     * How long a thread waiting for work or for the others spins before it parks, in spins (some
     * microseconds): long enough to catch the next window after a short merge, short enough to
     * leave the core to the planning threads.
     */
    private static final int SPINS = 200;

    private final int threads;
    private final Thread[] workers;
    /** Spin only when each thread can have a core of its own; else park at once. */
    private final int spins;
    private final AtomicInteger nextRobot = new AtomicInteger();
    private final AtomicInteger unfinishedWorkers = new AtomicInteger();
    private volatile int generation;
    private volatile boolean closed;
    private volatile Thread caller;
    /** Set and read by the calling thread alone. */
    private boolean sharing = true;
    private IntConsumer task;
    private int robots;
    private int chunk;
    /** The failure of the lowest robot id in the current call, and that id. */
    private Throwable failure;
    private int failedRobot;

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
        if (alone()) {
            for (int robot = 0; robot < count; robot++) {
                robotTask.accept(robot);
            }
            return;
        }
        task = robotTask;
        robots = count;
        chunk = Math.max(1, count / (threads * 8));
        failure = null;
        failedRobot = Integer.MAX_VALUE;
        nextRobot.set(0);
        unfinishedWorkers.set(workers.length);
        caller = Thread.currentThread();
        generation++;
        for (Thread worker : workers) {
            LockSupport.unpark(worker);
        }
        runChunks();
        for (int spin = 0; unfinishedWorkers.get() > 0; spin++) {
            if (spin < spins) {
                Thread.onSpinWait();
            } else {
                LockSupport.park(this);
            }
        }
        Throwable failed = failure;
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
     * True if the calling thread is the only one, or sharing is off: {@link #forEachRobot} then
     * runs the robots on it in id order.
     */
    boolean alone() {
        return workers.length == 0 || !sharing;
    }

    /**
     * Turns sharing on (the default) or off: off, every call runs on the calling thread alone and
     * the workers wait, parked, until it is on again. Call it between calls of {@link #forEachRobot}.
     */
    void share(boolean on) {
        sharing = on;
    }

    private void work() {
        int seen = 0;
        while (true) {
            for (int spin = 0; generation == seen && !closed; spin++) {
                if (spin < spins) {
                    Thread.onSpinWait();
                } else {
                    LockSupport.park(this);
                }
            }
            if (closed) {
                return;
            }
            seen = generation;
            runChunks();
            if (unfinishedWorkers.decrementAndGet() == 0) {
                LockSupport.unpark(caller);
            }
        }
    }

    private void runChunks() {
        IntConsumer robotTask = task;
        int count = robots;
        for (int start = nextRobot.getAndAdd(chunk); start < count; start = nextRobot.getAndAdd(chunk)) {
            int end = Math.min(count, start + chunk);
            for (int robot = start; robot < end; robot++) {
                try {
                    robotTask.accept(robot);
                } catch (Throwable t) {
                    failed(robot, t);
                }
            }
        }
    }

    private synchronized void failed(int robot, Throwable t) {
        if (robot < failedRobot) {
            failedRobot = robot;
            failure = t;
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
}
