package org.starl.runtime.plan;

import java.util.concurrent.Executor;
import java.util.function.Consumer;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.Clock;

/**
 * Planning on a virtual clock: the result of a plan submitted at virtual time {@code t} is
 * delivered at {@code t + baseDelayMicros + perNodeDelayMicros × nodes}, a modelled planning
 * delay. Deterministic given the random source: the plan depends only on the request and the
 * robot's planner stream, and the robot's plans are computed one after another in the order
 * submitted, so it does not matter where or when they are computed.
 *
 * <p>Where: on the {@code background} executor, if given (the threads of a simulation run), so
 * that a robot's plan is computed while the robots run on; it is needed only at
 * {@code t + baseDelayMicros}, when the robot's clock computes it itself if no planning thread
 * has begun it (a {@link SharedPlan}), or waits for it if one has, and then schedules its
 * delivery after the part of the delay that depends on its size. Without one, it is computed
 * when submitted, and virtual time stands still meanwhile.
 */
public final class DeferredPlanning implements PlanningService {
    private final Clock clock;
    private final RrtPlanner planner;
    private final RandomSource random;
    private final long baseDelayMicros;
    private final long perNodeDelayMicros;
    private final Executor background;
    /** The last plan submitted: the next one starts after it, as they share the random stream. */
    private SharedPlan last = SharedPlan.first();
    private boolean closed;

    /**
     * Plans computed as they are submitted.
     *
     * @param random the robot's planner stream
     */
    public DeferredPlanning(Clock clock, RandomSource random, long baseDelayMicros, long perNodeDelayMicros) {
        this(clock, random, baseDelayMicros, perNodeDelayMicros, Runnable::run);
    }

    /**
     * Plans computed on {@code background}, each needed by the clock {@code baseDelayMicros}
     * after it was submitted.
     *
     * @param random the robot's planner stream, used by nothing else
     */
    public DeferredPlanning(Clock clock, RandomSource random, long baseDelayMicros, long perNodeDelayMicros,
                            Executor background) {
        this(clock, random, baseDelayMicros, perNodeDelayMicros, background, new RrtPlanner());
    }

    /**
     * Plans computed by {@code planner}, which other robots' planning may share (so that they
     * share what it remembers of the maps), on {@code background}, each needed by the clock
     * {@code baseDelayMicros} after it was submitted.
     *
     * @param random the robot's planner stream, used by nothing else
     */
    public DeferredPlanning(Clock clock, RandomSource random, long baseDelayMicros, long perNodeDelayMicros,
                            Executor background, RrtPlanner planner) {
        this.planner = planner;
        this.clock = clock;
        this.random = random;
        this.baseDelayMicros = baseDelayMicros;
        this.perNodeDelayMicros = perNodeDelayMicros;
        this.background = background;
    }

    @Override
    public Ticket submit(PlanRequest request, Consumer<PlanResult> onResult) {
        // After the previous plan, whatever became of it: a failed plan fails only its own call.
        SharedPlan plan = last.then(() -> planner.plan(request, random, () -> false), background);
        last = plan;
        boolean[] cancelled = {false};
        clock.schedule(baseDelayMicros, () -> {
            PlanResult result = plan.result();
            clock.schedule(perNodeDelayMicros * result.nodes(), () -> {
                if (!cancelled[0] && !closed) {
                    onResult.accept(result);
                }
            });
        });
        return () -> cancelled[0] = true;
    }

    @Override
    public void close() {
        closed = true;
    }
}
