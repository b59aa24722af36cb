package org.starl.platforms.android.app;

import java.io.UncheckedIOException;
import java.io.Writer;
import java.util.Collections;
import java.util.List;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.platform.PlatformParameters;
import org.starl.runtime.trace.ShiftedTrace;
import org.starl.runtime.trace.TraceSink;
import org.starl.runtime.trace.TraceWriter;

/**
 * The phone's trace file: the project's one {@link TraceWriter}, its times counted from the
 * first event, and a write that fails (the phone's storage full) kept as the reason instead
 * of thrown, so a trace that cannot be written never stops the robot.
 */
final class PhoneTrace implements TraceSink {
    private final TraceWriter writer;
    private final ShiftedTrace events;
    private volatile String failure;

    /** Writes the {@code meta} line for robot {@code robotId} on {@code platform}. */
    PhoneTrace(Writer out, int robotId, String platform, PlatformParameters parameters) {
        writer = new TraceWriter(out);
        events = ShiftedTrace.fromFirstEvent(writer.forRobot(robotId));
        guard(() -> writer.header("starl-android robot " + robotId, robotId, Collections.singletonList(
                new TraceWriter.RobotHeader(robotId, platform, parameters.qdMm(), parameters.dtS(),
                        parameters.radiusMm(), parameters.dims()))));
    }

    /** The last line, at robot clock time {@code timeMicros}; then the file is flushed. */
    void finish(long timeMicros, String reason) {
        guard(() -> writer.end(events.shift(timeMicros), reason));
    }

    /** Pushes what was written to the file. */
    void flush() {
        guard(writer::flush);
    }

    /** Closes the file. */
    void close() {
        guard(writer::close);
    }

    /** Why writing failed, or null. */
    String failure() {
        return failure;
    }

    @Override
    public void position(long t, ItemPosition p, double yawRad) {
        guard(() -> events.position(t, p, yawRad));
    }

    @Override
    public void reachAvoid(long t, ItemPosition target, Obstacles unsafe) {
        guard(() -> events.reachAvoid(t, target, unsafe));
    }

    @Override
    public void flags(long t, boolean active, boolean done, boolean failed) {
        guard(() -> events.flags(t, active, done, failed));
    }

    @Override
    public void planFound(long t, List<ItemPosition> waypoints, double lengthMm, int nodes) {
        guard(() -> events.planFound(t, waypoints, lengthMm, nodes));
    }

    @Override
    public void planGaveUp(long t, String reason, int nodes) {
        guard(() -> events.planGaveUp(t, reason, nodes));
    }

    @Override
    public void block(long t, String name) {
        guard(() -> events.block(t, name));
    }

    @Override
    public void shared(long t, String name, int owner, Object value) {
        guard(() -> events.shared(t, name, owner, value));
    }

    @Override
    public void log(long t, String text) {
        guard(() -> events.log(t, text));
    }

    @Override
    public void programStopped(long t, String reason) {
        guard(() -> events.programStopped(t, reason));
    }

    private void guard(Runnable write) {
        if (failure != null) {
            return;
        }
        try {
            write.run();
        } catch (UncheckedIOException e) {
            failure = "the trace cannot be written: " + e.getCause().getMessage();
        }
    }
}
