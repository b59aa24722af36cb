package org.starl.runtime.plan;

import java.util.function.Consumer;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.Clock;

/**
 * Planning on a virtual clock: the plan is computed when it is submitted (virtual time stands
 * still meanwhile) and its result delivered after a modelled planning delay of
 * {@code baseDelayMicros + perNodeDelayMicros × nodes}. Deterministic given the random source.
 */
public final class DeferredPlanning implements PlanningService {
    private final Clock clock;
    private final RrtPlanner planner = new RrtPlanner();
    private final RandomSource random;
    private final long baseDelayMicros;
    private final long perNodeDelayMicros;
    private boolean closed;

    /**
     * @param random the robot's planner stream
     */
    public DeferredPlanning(Clock clock, RandomSource random, long baseDelayMicros, long perNodeDelayMicros) {
        this.clock = clock;
        this.random = random;
        this.baseDelayMicros = baseDelayMicros;
        this.perNodeDelayMicros = perNodeDelayMicros;
    }

    @Override
    public Ticket submit(PlanRequest request, Consumer<PlanResult> onResult) {
        PlanResult result = planner.plan(request, random, () -> false);
        long delay = baseDelayMicros + perNodeDelayMicros * result.nodes();
        boolean[] cancelled = {false};
        clock.schedule(delay, () -> {
            if (!cancelled[0] && !closed) {
                onResult.accept(result);
            }
        });
        return () -> cancelled[0] = true;
    }

    @Override
    public void close() {
        closed = true;
    }
}
