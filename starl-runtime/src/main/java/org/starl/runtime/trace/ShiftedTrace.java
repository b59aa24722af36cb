package org.starl.runtime.trace;

import java.util.List;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;

/**
 * A trace sink that writes a real robot's clock times (microseconds since the Unix epoch) as
 * times since the start of the run, so a real run's trace reads like a simulation's.
 */
public final class ShiftedTrace implements TraceSink {
    private final TraceSink out;
    private long originMicros;

    /** Times are written relative to {@code originMicros}, the robot clock's time at the start. */
    public ShiftedTrace(TraceSink out, long originMicros) {
        this.out = out;
        this.originMicros = originMicros;
    }

    /**
     * Times are written relative to the first event's, for a robot whose clock starts after its
     * trace sink is made (the phone's robot makes its own clock).
     */
    public static ShiftedTrace fromFirstEvent(TraceSink out) {
        return new ShiftedTrace(out, -1);
    }

    /** {@code t} of the robot's clock as a time of the trace. */
    public synchronized long shift(long t) {
        if (originMicros < 0) {
            originMicros = t;
        }
        return Math.max(0, t - originMicros);
    }

    @Override
    public void position(long t, ItemPosition position, double yawRad) {
        out.position(shift(t), position, yawRad);
    }

    @Override
    public void reachAvoid(long t, ItemPosition target, Obstacles unsafe) {
        out.reachAvoid(shift(t), target, unsafe);
    }

    @Override
    public void flags(long t, boolean active, boolean done, boolean failed) {
        out.flags(shift(t), active, done, failed);
    }

    @Override
    public void planFound(long t, List<ItemPosition> waypoints, double lengthMm, int nodes) {
        out.planFound(shift(t), waypoints, lengthMm, nodes);
    }

    @Override
    public void planGaveUp(long t, String reason, int nodes) {
        out.planGaveUp(shift(t), reason, nodes);
    }

    @Override
    public void block(long t, String name) {
        out.block(shift(t), name);
    }

    @Override
    public void shared(long t, String name, int owner, Object value) {
        out.shared(shift(t), name, owner, value);
    }

    @Override
    public void log(long t, String text) {
        out.log(shift(t), text);
    }

    @Override
    public void programStopped(long t, String reason) {
        out.programStopped(shift(t), reason);
    }
}
