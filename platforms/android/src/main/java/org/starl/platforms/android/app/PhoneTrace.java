package org.starl.platforms.android.app;

import java.io.IOException;
import java.io.Writer;
import java.util.List;
import org.starl.runtime.geom.BoxObstacle;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacle;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.PlanarPoint;
import org.starl.runtime.geom.PrismObstacle;
import org.starl.runtime.geom.RoundObstacle;
import org.starl.runtime.geom.StarlText;
import org.starl.runtime.platform.PlatformParameters;
import org.starl.runtime.trace.TraceSink;

/**
 * One phone robot's trace, in the trace format every other run writes (docs/reference/trace.md),
 * so {@code starl check} and {@code starl plot} read it as they read {@code starl run}'s: a
 * {@code meta} line naming this robot, its events with times in seconds since the start, an
 * {@code end} line. It spells numbers exactly as the simulator's trace writer does (times from
 * integer microseconds, millimetres to 0.001, radians to 1e-6); the simulator's writer lives in
 * a module the phone does not ship, and {@code PhoneTraceTest} holds the two to the same bytes.
 *
 * <p>Events arrive on the robot's clock. A failure to write is kept and reported by
 * {@link #failure()}, never thrown into the robot.
 */
public final class PhoneTrace implements TraceSink {
    private final Writer out;
    private final int robot;
    private long originMicros = -1;
    private final StringBuilder line = new StringBuilder(256);
    private volatile String failure;

    /**
     * Writes the {@code meta} line for robot {@code robotId} on {@code platform}. The time of
     * the first event is written as 0, and every later one relative to it.
     */
    public PhoneTrace(Writer out, int robotId, String platform, PlatformParameters parameters) {
        this.out = out;
        this.robot = robotId;
        begin("meta", -1);
        line.append(",\"format\":\"starl-trace/1\",\"scenario\":");
        string("starl-android robot " + robotId);
        line.append(",\"seed\":").append(robotId).append(",\"robots\":[{\"id\":").append(robotId)
                .append(",\"platform\":");
        string(platform);
        line.append(",\"qdMm\":");
        millimetres(parameters.qdMm());
        line.append(",\"dtS\":");
        fixed(Math.round(parameters.dtS() * 1_000_000), 1_000_000, 6);
        line.append(",\"radiusMm\":");
        millimetres(parameters.radiusMm());
        line.append(",\"dims\":").append(parameters.dims()).append("}]");
        end();
    }

    /** The last line, at robot clock time {@code timeMicros}; then the file is flushed. */
    public void finish(long timeMicros, String reason) {
        begin("end", shift(timeMicros));
        line.append(",\"reason\":");
        string(reason);
        end();
        flush();
    }

    /** Pushes what was written to the file. */
    public void flush() {
        try {
            out.flush();
        } catch (IOException e) {
            failed(e);
        }
    }

    /** Closes the file. */
    public void close() {
        try {
            out.close();
        } catch (IOException e) {
            failed(e);
        }
    }

    /** Why writing failed, or null. */
    public String failure() {
        return failure;
    }

    @Override
    public void position(long t, ItemPosition p, double yawRad) {
        event("pos", t);
        line.append(",\"x\":");
        millimetres(p.x());
        line.append(",\"y\":");
        millimetres(p.y());
        line.append(",\"z\":");
        millimetres(p.z());
        line.append(",\"yaw\":");
        if (Double.isNaN(yawRad) || Double.isInfinite(yawRad)) {
            line.append("null");
        } else {
            fixed(Math.round(yawRad * 1_000_000), 1_000_000, 6);
        }
        end();
    }

    @Override
    public void reachAvoid(long t, ItemPosition target, Obstacles unsafe) {
        event("reachavoid", t);
        line.append(",\"target\":");
        point(target);
        line.append(",\"unsafe\":");
        obstacles(unsafe);
        end();
    }

    @Override
    public void flags(long t, boolean active, boolean done, boolean failed) {
        event("flags", t);
        line.append(",\"active\":").append(active).append(",\"done\":").append(done).append(",\"failed\":")
                .append(failed);
        end();
    }

    @Override
    public void planFound(long t, List<ItemPosition> waypoints, double lengthMm, int nodes) {
        event("plan", t);
        line.append(",\"waypoints\":[");
        for (int i = 0; i < waypoints.size(); i++) {
            line.append(i == 0 ? "" : ",");
            point(waypoints.get(i));
        }
        line.append("],\"lengthMm\":");
        millimetres(lengthMm);
        line.append(",\"nodes\":").append(nodes);
        end();
    }

    @Override
    public void planGaveUp(long t, String reason, int nodes) {
        event("giveup", t);
        line.append(",\"reason\":");
        string(reason);
        line.append(",\"nodes\":").append(nodes);
        end();
    }

    @Override
    public void block(long t, String name) {
        event("block", t);
        line.append(",\"name\":");
        string(name);
        end();
    }

    @Override
    public void shared(long t, String name, int owner, Object value) {
        event("shared", t);
        line.append(",\"name\":");
        string(name);
        line.append(",\"owner\":").append(owner).append(",\"value\":");
        value(value);
        end();
    }

    @Override
    public void log(long t, String text) {
        event("log", t);
        line.append(",\"text\":");
        string(text);
        end();
    }

    @Override
    public void programStopped(long t, String reason) {
        event("stopped", t);
        line.append(",\"reason\":");
        string(reason);
        end();
    }

    private long shift(long t) {
        if (originMicros < 0) {
            originMicros = t;
        }
        return Math.max(0, t - originMicros);
    }

    private void event(String name, long t) {
        begin(name, shift(t));
        line.append(",\"robot\":").append(robot);
    }

    private void begin(String event, long timeMicros) {
        line.setLength(0);
        line.append("{\"ev\":\"").append(event).append('"');
        if (timeMicros >= 0) {
            line.append(",\"t\":");
            fixed(timeMicros, 1_000_000, 6);
        }
    }

    private void end() {
        line.append("}\n");
        if (failure != null) {
            return;
        }
        try {
            out.append(line);
        } catch (IOException e) {
            failed(e);
        }
    }

    private void failed(IOException e) {
        if (failure == null) {
            failure = "cannot write the trace: " + e.getMessage();
        }
    }

    private void value(Object value) {
        if (value instanceof Long || value instanceof Boolean) {
            line.append(value);
        } else if (value instanceof Double) {
            double d = (Double) value;
            line.append(Double.isNaN(d) || Double.isInfinite(d) ? "null" : StarlText.ofFloat(d));
        } else if (value instanceof String) {
            string((String) value);
        } else if (value instanceof ItemPosition) {
            point((ItemPosition) value);
        } else if (value instanceof List<?>) {
            List<?> list = (List<?>) value;
            line.append('[');
            for (int i = 0; i < list.size(); i++) {
                line.append(i == 0 ? "" : ",");
                value(list.get(i));
            }
            line.append(']');
        } else {
            string(String.valueOf(value));
        }
    }

    private void point(ItemPosition p) {
        line.append("{\"x\":");
        millimetres(p.x());
        line.append(",\"y\":");
        millimetres(p.y());
        line.append(",\"z\":");
        millimetres(p.z());
        line.append('}');
    }

    private void triple(ItemPosition p) {
        line.append('[');
        millimetres(p.x());
        line.append(',');
        millimetres(p.y());
        line.append(',');
        millimetres(p.z());
        line.append(']');
    }

    private void obstacles(Obstacles unsafe) {
        line.append('[');
        List<Obstacle> items = unsafe.items();
        for (int i = 0; i < items.size(); i++) {
            line.append(i == 0 ? "" : ",");
            Obstacle obstacle = items.get(i);
            if (obstacle instanceof BoxObstacle) {
                BoxObstacle box = (BoxObstacle) obstacle;
                line.append("{\"type\":\"box\",\"min\":");
                triple(box.min());
                line.append(",\"max\":");
                triple(box.max());
                line.append('}');
            } else if (obstacle instanceof PrismObstacle) {
                PrismObstacle prism = (PrismObstacle) obstacle;
                line.append("{\"type\":\"polygon\",\"points\":[");
                for (int c = 0; c < prism.corners().size(); c++) {
                    PlanarPoint corner = prism.corners().get(c);
                    line.append(c == 0 ? "[" : ",[");
                    millimetres(corner.x());
                    line.append(',');
                    millimetres(corner.y());
                    line.append(']');
                }
                line.append("],\"zmin\":");
                millimetres(prism.zMinMm());
                line.append(",\"zmax\":");
                millimetres(prism.zMaxMm());
                line.append('}');
            } else if (obstacle instanceof RoundObstacle) {
                RoundObstacle round = (RoundObstacle) obstacle;
                line.append("{\"type\":\"").append(round.column() ? "column" : "ball").append("\",\"center\":");
                triple(round.center());
                line.append(",\"radiusMm\":");
                millimetres(round.radiusMm());
                line.append('}');
            } else {
                string(String.valueOf(obstacle));
            }
        }
        line.append(']');
    }

    /** A JSON string (RFC 8259 escapes; a lone surrogate escaped). */
    private void string(String text) {
        line.append('"');
        for (int i = 0; i < text.length(); i++) {
            char c = text.charAt(i);
            if (c == '"') {
                line.append("\\\"");
            } else if (c == '\\') {
                line.append("\\\\");
            } else if (c == '\n') {
                line.append("\\n");
            } else if (c == '\r') {
                line.append("\\r");
            } else if (c == '\t') {
                line.append("\\t");
            } else if (c < 0x20 || Character.isSurrogate(c) && !pairedSurrogateAt(text, i)) {
                line.append(String.format("\\u%04x", (int) c));
            } else {
                line.append(c);
            }
        }
        line.append('"');
    }

    private static boolean pairedSurrogateAt(String text, int i) {
        char c = text.charAt(i);
        if (Character.isHighSurrogate(c)) {
            return i + 1 < text.length() && Character.isLowSurrogate(text.charAt(i + 1));
        }
        return i > 0 && Character.isHighSurrogate(text.charAt(i - 1));
    }

    private void millimetres(double value) {
        if (Double.isNaN(value) || Double.isInfinite(value)) {
            line.append("null");
            return;
        }
        fixed(Math.round(value * 1000), 1000, 3);
    }

    /** {@code scaled / unit} in decimal, exactly, trailing zeros dropped. */
    private void fixed(long scaled, long unit, int digits) {
        if (scaled < 0) {
            line.append('-');
            scaled = -scaled;
        }
        line.append(scaled / unit);
        long fraction = scaled % unit;
        if (fraction != 0) {
            String tail = Long.toString(fraction);
            int end = tail.length();
            while (tail.charAt(end - 1) == '0') {
                end--;
            }
            line.append('.');
            for (int i = tail.length(); i < digits; i++) {
                line.append('0');
            }
            line.append(tail, 0, end);
        }
    }
}
