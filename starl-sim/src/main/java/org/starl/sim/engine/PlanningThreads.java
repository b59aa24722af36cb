package org.starl.sim.engine;

import java.util.concurrent.Executor;

/**
 * Where a run's plans are computed: on the run's threads while it goes on ({@link RobotWorkers},
 * which compute them between windows), so that a robot planning holds no window up; else, before
 * the run and after it, at once on the thread that asks. Either way the plans are the same
 * ({@link org.starl.runtime.plan.DeferredPlanning}). The robots are given this executor when
 * they are put together, before the run's threads exist.
 */
final class PlanningThreads implements Executor, AutoCloseable {
    /** Null while no run goes on. */
    private volatile Executor threads;

    /** From now on until {@link #close()}, plans go to {@code runThreads}. */
    void start(Executor runThreads) {
        threads = runThreads;
    }

    @Override
    public void execute(Runnable plan) {
        Executor current = threads;
        if (current == null) {
            plan.run();
        } else {
            current.execute(plan);
        }
    }

    @Override
    public void close() {
        threads = null;
    }
}
