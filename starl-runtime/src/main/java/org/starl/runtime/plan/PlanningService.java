package org.starl.runtime.plan;

import java.util.function.Consumer;

/**
 * Runs the planner without stalling the robot's clock: on a robot on a thread of its own
 * ({@link ThreadedPlanning}), in the simulator as an event whose result arrives after a
 * modelled planning delay ({@link DeferredPlanning}), so a run stays deterministic.
 * Results are delivered on the robot's clock.
 */
public interface PlanningService extends AutoCloseable {

    /** Starts planning {@code request}; {@code onResult} is called on the robot's clock unless cancelled first. */
    Ticket submit(PlanRequest request, Consumer<PlanResult> onResult);

    /** Stops planning; pending results are never delivered. */
    @Override
    void close();

    /** A plan in progress. */
    interface Ticket {
        /** Abandons the plan: its result, if any, is never delivered. */
        void cancel();
    }
}
