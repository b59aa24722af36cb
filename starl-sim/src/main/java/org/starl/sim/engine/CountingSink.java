package org.starl.sim.engine;

import java.util.List;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.trace.TraceSink;

/**
 * Counts what a robot's summary reports, and passes every event on to the trace; tells each
 * log line and each block's effect to the simulation (for {@code --log} and recorded variables).
 */
final class CountingSink implements TraceSink {
    /** What the simulation is told of, besides the trace. */
    interface Events {
        /** The program logged {@code text} at {@code timeMicros}. */
        void logged(long timeMicros, String text);

        /** A block's effect ran at {@code timeMicros}. */
        void blockRan(long timeMicros);
    }

    private final TraceSink next;
    private final Events events;
    long calls;
    long done;
    long failed;
    long gaveUp;
    /** The last path the planner found, for a viewer; empty before the first. */
    volatile List<ItemPosition> lastPlan = List.of();
    private boolean wasDone;
    private boolean wasFailed;

    CountingSink(TraceSink next, Events events) {
        this.next = next;
        this.events = events;
    }

    @Override
    public void position(long t, ItemPosition position, double yawRad) {
        next.position(t, position, yawRad);
    }

    @Override
    public void reachAvoid(long t, ItemPosition target, Obstacles unsafe) {
        calls++;
        next.reachAvoid(t, target, unsafe);
    }

    @Override
    public void flags(long t, boolean active, boolean isDone, boolean isFailed) {
        if (isDone && !wasDone) {
            done++;
        }
        if (isFailed && !wasFailed) {
            failed++;
        }
        wasDone = isDone;
        wasFailed = isFailed;
        next.flags(t, active, isDone, isFailed);
    }

    @Override
    public void block(long t, String name) {
        next.block(t, name);
        events.blockRan(t);
    }

    @Override
    public void shared(long t, String name, int owner, Object value) {
        next.shared(t, name, owner, value);
    }

    @Override
    public void log(long t, String text) {
        next.log(t, text);
        events.logged(t, text);
    }

    @Override
    public void programStopped(long t, String reason) {
        next.programStopped(t, reason);
    }

    @Override
    public void planFound(long t, List<ItemPosition> waypoints, double lengthMm, int nodes) {
        lastPlan = List.copyOf(waypoints);
        next.planFound(t, waypoints, lengthMm, nodes);
    }

    @Override
    public void planGaveUp(long t, String reason, int nodes) {
        gaveUp++;
        next.planGaveUp(t, reason, nodes);
    }
}
