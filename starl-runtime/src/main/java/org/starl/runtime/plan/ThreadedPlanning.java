package org.starl.runtime.plan;

import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.function.Consumer;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.Clock;

/**
 * Planning on a robot: one planner thread; results are handed to the robot's clock. A newer
 * request does not wait for an older one to finish: cancelling makes the older search stop
 * at its next sample.
 */
public final class ThreadedPlanning implements PlanningService {
    private final Clock clock;
    private final RandomSource random;
    private final RrtPlanner planner = new RrtPlanner();
    private final ExecutorService thread;
    private final AtomicBoolean closed = new AtomicBoolean();

    /**
     * @param random the robot's planner stream, used on the planner thread only
     */
    public ThreadedPlanning(Clock clock, RandomSource random, String threadName) {
        this.clock = clock;
        this.random = random;
        this.thread = Executors.newSingleThreadExecutor(runnable -> {
            Thread t = new Thread(runnable, threadName);
            t.setDaemon(true);
            return t;
        });
    }

    @Override
    public Ticket submit(PlanRequest request, Consumer<PlanResult> onResult) {
        AtomicBoolean cancelled = new AtomicBoolean();
        thread.execute(() -> {
            if (cancelled.get() || closed.get()) {
                return;
            }
            PlanResult result = planner.plan(request, random, () -> cancelled.get() || closed.get());
            clock.execute(() -> {
                if (!cancelled.get() && !closed.get()) {
                    onResult.accept(result);
                }
            });
        });
        return () -> cancelled.set(true);
    }

    @Override
    public void close() {
        closed.set(true);
        thread.shutdownNow();
    }
}
