package org.starl.runtime.plan;

import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CompletionException;
import java.util.concurrent.Executor;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.function.Supplier;

/**
 * One of a robot's plans, computed once by whichever thread comes to it first: a planning
 * thread that takes it from the queue, or the robot's own thread when it needs the result and
 * no planning thread has begun it. A robot whose plan is still queued behind other robots'
 * then computes it rather than waits for it, so neither it nor the window it runs in is held up
 * by a queue it is not at the head of.
 *
 * <p>A robot's plans share its random stream, so each starts only after the one before it has
 * ended, whichever threads compute them: it is handed to the planning threads only then, and a
 * robot that needs it first computes whatever of the ones before is still unbegun.
 */
final class SharedPlan implements Runnable {
    private final Supplier<PlanResult> computation;
    private final AtomicBoolean begun = new AtomicBoolean();
    private final CompletableFuture<PlanResult> result = new CompletableFuture<>();
    /** The robot's plan before this one until this one has begun, then null, so that no chain of ended plans is kept. */
    private SharedPlan previous;

    private SharedPlan(SharedPlan previous, Supplier<PlanResult> computation) {
        this.previous = previous;
        this.computation = computation;
    }

    /** A plan with none before it, as if one had ended already. */
    static SharedPlan first() {
        SharedPlan ended = new SharedPlan(null, () -> null);
        ended.run();
        return ended;
    }

    /**
     * The plan that comes after this one: {@code computation}, handed to {@code background}
     * when this one has ended, whether it gave a result or threw.
     */
    SharedPlan then(Supplier<PlanResult> computation, Executor background) {
        SharedPlan next = new SharedPlan(this, computation);
        result.whenComplete((ignoredResult, ignoredFailure) -> background.execute(next));
        return next;
    }

    /** Computes the plan unless another thread has begun it. */
    @Override
    public void run() {
        if (!begun.compareAndSet(false, true)) {
            return;
        }
        SharedPlan before = previous;
        previous = null;
        if (before != null) {
            before.awaitEnd();
        }
        try {
            result.complete(computation.get());
        } catch (RuntimeException | Error thrown) {
            result.completeExceptionally(thrown);
        }
    }

    /**
     * The plan's result, computed on this thread if no other has begun it, else waited for; the
     * planner's own exception if it threw.
     */
    PlanResult result() {
        run();
        try {
            return result.join();
        } catch (CompletionException e) {
            if (e.getCause() instanceof RuntimeException thrown) {
                throw thrown;
            }
            if (e.getCause() instanceof Error error) {
                throw error;
            }
            throw e;
        }
    }

    /** Returns once the plan has ended, computing it here if no thread has begun it. */
    private void awaitEnd() {
        run();
        result.handle((ignoredResult, ignoredFailure) -> null).join();
    }
}
