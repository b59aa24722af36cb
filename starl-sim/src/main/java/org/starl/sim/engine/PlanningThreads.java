package org.starl.sim.engine;

import java.util.concurrent.Executor;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;

/**
 * Where a run's plans are computed: on planning threads of their own while a run on several
 * threads goes on, so that a robot planning holds no window up; else at once, on the thread
 * that asks. Either way the plans are the same ({@link org.starl.runtime.plan.DeferredPlanning}).
 */
final class PlanningThreads implements Executor, AutoCloseable {
    /** Null while no run on several threads goes on. */
    private volatile ExecutorService pool;

    /** From now on until {@link #close()}, plans go to {@code threads} threads (none if 1). */
    void start(int threads) {
        pool = threads == 1 ? null : Executors.newFixedThreadPool(threads, task -> {
            Thread thread = new Thread(task, "starl-sim-planner");
            thread.setDaemon(true);
            return thread;
        });
    }

    @Override
    public void execute(Runnable plan) {
        ExecutorService threads = pool;
        if (threads == null) {
            plan.run();
        } else {
            threads.execute(plan);
        }
    }

    @Override
    public void close() {
        ExecutorService threads = pool;
        pool = null;
        if (threads != null) {
            threads.shutdownNow();
        }
    }
}
