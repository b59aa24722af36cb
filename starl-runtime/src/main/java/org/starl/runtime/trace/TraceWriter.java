package org.starl.runtime.trace;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.io.Writer;
import java.util.List;
import java.util.Map;
import org.starl.runtime.geom.BoxObstacle;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacle;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.PlanarPoint;
import org.starl.runtime.geom.PrismObstacle;
import org.starl.runtime.geom.RoundObstacle;
import org.starl.runtime.geom.StarlText;

/**
 * Writes a run as JSON Lines in the trace format (docs/simulator.md). Every event is built as one whole line and handed to
 * the writer in one piece, so an interrupted run's file ends with a complete line. Events
 * arrive in time order because the simulator runs them in time order. Each event is written
 * under the writer's lock: on a real robot several threads write (the robot's clock, the
 * planner, the status line, messages from the command line), and their lines must not mix.
 *
 * <p>One concept in one class, though long: the trace format has one writer, and its events
 * and the way it writes their values (positions, obstacles, counts) are that format.
 */
public final class TraceWriter implements AutoCloseable {
    /** What the header says of one robot. */
    public record RobotHeader(int id, String platform, double qdMm, double dtS, double radiusMm, int dims) {
    }

    private final Writer out;
    private final StringBuilder line = new StringBuilder(256);
    private long lines;

    /** A writer onto {@code out}, which it buffers through nothing of its own: give it a buffered writer. */
    public TraceWriter(Writer out) {
        this.out = out;
    }

    /**
     * Appends the line {@code formatted[start, end)}, newline included, that another writer
     * formatted: the simulator's robots write their lines apart, each with a writer of its own,
     * and the run merges them into its trace in order.
     */
    public synchronized void line(CharSequence formatted, int start, int end) {
        try {
            out.append(formatted, start, end);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        lines++;
    }

    /** The first line. */
    public synchronized void header(String scenario, long seed, List<RobotHeader> robots) {
        begin("meta", -1);
        line.append(",\"format\":\"starl-trace/1\",\"scenario\":");
        JsonText.string(line, scenario);
        line.append(",\"seed\":").append(seed).append(",\"robots\":[");
        for (int i = 0; i < robots.size(); i++) {
            RobotHeader robot = robots.get(i);
            line.append(i == 0 ? "" : ",").append("{\"id\":").append(robot.id()).append(",\"platform\":");
            JsonText.string(line, robot.platform());
            line.append(",\"qdMm\":");
            JsonText.millimetres(line, robot.qdMm());
            line.append(",\"dtS\":");
            JsonText.seconds(line, Math.round(robot.dtS() * 1_000_000));
            line.append(",\"radiusMm\":");
            JsonText.millimetres(line, robot.radiusMm());
            line.append(",\"dims\":").append(robot.dims()).append('}');
        }
        line.append(']');
        end();
    }

    /**
     * The second line: the world's bounds, its obstacles and the way-points, so that a plot or
     * a replay can draw the run from the trace alone (written at time 0).
     */
    public synchronized void world(ItemPosition min, ItemPosition max, Obstacles obstacles,
                                   List<ItemPosition> waypoints) {
        begin("world", 0);
        line.append(",\"min\":");
        triple(min);
        line.append(",\"max\":");
        triple(max);
        line.append(",\"obstacles\":");
        obstacles(obstacles);
        line.append(",\"waypoints\":[");
        for (int i = 0; i < waypoints.size(); i++) {
            line.append(i == 0 ? "" : ",");
            triple(waypoints.get(i));
        }
        line.append(']');
        end();
    }

    /** The sink of robot {@code robotId}; times are converted from the simulation clock. */
    public TraceSink forRobot(int robotId) {
        return new RobotSink(robotId);
    }

    /** A scripted fault happened to one robot. */
    public synchronized void fault(long timeMicros, String kind, int robot) {
        begin("fault", timeMicros);
        line.append(",\"kind\":");
        JsonText.string(line, kind);
        line.append(",\"robot\":").append(robot);
        end();
    }

    /** A scripted fault happened between groups of robots. */
    public synchronized void fault(long timeMicros, String kind, List<List<Integer>> groups) {
        begin("fault", timeMicros);
        line.append(",\"kind\":");
        JsonText.string(line, kind);
        line.append(",\"groups\":[");
        for (int g = 0; g < groups.size(); g++) {
            line.append(g == 0 ? "" : ",").append('[');
            List<Integer> group = groups.get(g);
            for (int i = 0; i < group.size(); i++) {
                line.append(i == 0 ? "" : ",").append(group.get(i));
            }
            line.append(']');
        }
        line.append(']');
        end();
    }

    /**
     * A recorded program variable of {@code robot} has {@code value} (in the forms of a shared
     * variable's value: Long, Double, Boolean, String, ItemPosition or a list of them; or
     * Obstacles, written as a list of obstacles): at time 0, then whenever a block's effect changed it.
     */
    public synchronized void variable(long timeMicros, int robot, String name, Object value) {
        begin("var", timeMicros);
        robot(robot);
        line.append(",\"name\":");
        JsonText.string(line, name);
        line.append(",\"value\":");
        value(value);
        end();
    }

    /** A robot touched an obstacle or another robot and stopped against it. */
    public synchronized void contact(long timeMicros, int robot, String with) {
        begin("contact", timeMicros);
        line.append(",\"robot\":").append(robot).append(",\"with\":");
        JsonText.string(line, with);
        end();
    }

    /**
     * What a real robot ({@code starl run}) rejected since it started, counts so far:
     * {@code frames} by reject reason, the datagrams its transport dropped, and what its
     * position feed dropped ({@code feed}). Readers that do not know the event ignore it.
     */
    public synchronized void rejected(long timeMicros, int robot, Map<String, Long> frames, long droppedDatagrams,
                         Map<String, Long> feed) {
        begin("rejected", timeMicros);
        robot(robot);
        line.append(",\"frames\":");
        counts(frames);
        line.append(",\"dropped\":").append(droppedDatagrams).append(",\"feed\":");
        counts(feed);
        end();
    }

    /** The last line. */
    public synchronized void end(long timeMicros, String reason) {
        begin("end", timeMicros);
        line.append(",\"reason\":");
        JsonText.string(line, reason);
        end();
        flush();
    }

    /** Lines written so far. */
    public synchronized long lines() {
        return lines;
    }

    /** Pushes what was written to the file. */
    public synchronized void flush() {
        try {
            out.flush();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    @Override
    public synchronized void close() {
        try {
            out.close();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    private void begin(String event, long timeMicros) {
        line.setLength(0);
        line.append("{\"ev\":\"").append(event).append('"');
        if (timeMicros >= 0) {
            line.append(",\"t\":");
            JsonText.seconds(line, timeMicros);
        }
    }

    private void robot(int robot) {
        line.append(",\"robot\":").append(robot);
    }

    private void end() {
        line.append("}\n");
        try {
            out.append(line);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        lines++;
    }

    private void counts(Map<String, Long> counts) {
        line.append('{');
        boolean first = true;
        for (Map.Entry<String, Long> count : counts.entrySet()) {
            line.append(first ? "" : ",");
            JsonText.string(line, count.getKey());
            line.append(':').append(count.getValue());
            first = false;
        }
        line.append('}');
    }

    private void position(String key, ItemPosition p) {
        line.append(",\"").append(key).append("\":");
        point(p);
    }

    private void point(ItemPosition p) {
        line.append('{');
        coordinates(p);
        line.append('}');
    }

    /** {@code "x":…,"y":…,"z":…} in millimetres: a point's fields, in an object of its own or in a {@code pos} event. */
    private void coordinates(ItemPosition p) {
        line.append("\"x\":");
        JsonText.millimetres(line, p.x());
        line.append(",\"y\":");
        JsonText.millimetres(line, p.y());
        line.append(",\"z\":");
        JsonText.millimetres(line, p.z());
    }

    private void obstacles(Obstacles unsafe) {
        line.append('[');
        List<Obstacle> items = unsafe.items();
        for (int i = 0; i < items.size(); i++) {
            line.append(i == 0 ? "" : ",");
            Obstacle obstacle = items.get(i);
            if (obstacle instanceof BoxObstacle box) {
                line.append("{\"type\":\"box\",\"min\":");
                triple(box.min());
                line.append(",\"max\":");
                triple(box.max());
                line.append('}');
            } else if (obstacle instanceof PrismObstacle prism) {
                line.append("{\"type\":\"polygon\",\"points\":[");
                for (int c = 0; c < prism.corners().size(); c++) {
                    PlanarPoint corner = prism.corners().get(c);
                    line.append(c == 0 ? "[" : ",[");
                    JsonText.millimetres(line, corner.x());
                    line.append(',');
                    JsonText.millimetres(line, corner.y());
                    line.append(']');
                }
                line.append("],\"zmin\":");
                JsonText.millimetres(line, prism.zMinMm());
                line.append(",\"zmax\":");
                JsonText.millimetres(line, prism.zMaxMm());
                line.append('}');
            } else if (obstacle instanceof RoundObstacle round) {
                line.append("{\"type\":\"").append(round.column() ? "column" : "ball").append("\",\"center\":");
                triple(round.center());
                line.append(",\"radiusMm\":");
                JsonText.millimetres(line, round.radiusMm());
                line.append('}');
            } else {
                throw new IllegalStateException("the trace has no form for the obstacle " + obstacle);
            }
        }
        line.append(']');
    }

    private void triple(ItemPosition p) {
        line.append('[');
        JsonText.millimetres(line, p.x());
        line.append(',');
        JsonText.millimetres(line, p.y());
        line.append(',');
        JsonText.millimetres(line, p.z());
        line.append(']');
    }

    private void value(Object value) {
        if (value instanceof Long || value instanceof Boolean) {
            line.append(value);
        } else if (value instanceof Double d) {
            if (d.isNaN() || d.isInfinite()) {
                line.append("null");
            } else {
                line.append(StarlText.ofFloat(d));
            }
        } else if (value instanceof String text) {
            JsonText.string(line, text);
        } else if (value instanceof ItemPosition p) {
            point(p);
        } else if (value instanceof Obstacles obstacles) {
            obstacles(obstacles);
        } else if (value instanceof List<?> list) {
            line.append('[');
            for (int i = 0; i < list.size(); i++) {
                line.append(i == 0 ? "" : ",");
                value(list.get(i));
            }
            line.append(']');
        } else {
            JsonText.string(line, String.valueOf(value));
        }
    }

    private final class RobotSink implements TraceSink {
        private final int robot;

        RobotSink(int robot) {
            this.robot = robot;
        }

        @Override
        public void position(long t, ItemPosition p, double yawRad) {
            synchronized (TraceWriter.this) {
                begin("pos", t);
                robot(robot);
                line.append(',');
                coordinates(p);
                line.append(",\"yaw\":");
                JsonText.radians(line, yawRad);
                end();
            }
        }

        @Override
        public void reachAvoid(long t, ItemPosition target, Obstacles unsafe) {
            synchronized (TraceWriter.this) {
                begin("reachavoid", t);
                robot(robot);
                TraceWriter.this.position("target", target);
                line.append(",\"unsafe\":");
                obstacles(unsafe);
                end();
            }
        }

        @Override
        public void flags(long t, boolean active, boolean done, boolean failed) {
            synchronized (TraceWriter.this) {
                begin("flags", t);
                robot(robot);
                line.append(",\"active\":").append(active).append(",\"done\":").append(done)
                        .append(",\"failed\":").append(failed);
                end();
            }
        }

        @Override
        public void block(long t, String name) {
            synchronized (TraceWriter.this) {
                begin("block", t);
                robot(robot);
                line.append(",\"name\":");
                JsonText.string(line, name);
                end();
            }
        }

        @Override
        public void shared(long t, String name, int owner, Object value) {
            synchronized (TraceWriter.this) {
                begin("shared", t);
                robot(robot);
                line.append(",\"name\":");
                JsonText.string(line, name);
                line.append(",\"owner\":").append(owner).append(",\"value\":");
                value(value);
                end();
            }
        }

        @Override
        public void log(long t, String text) {
            synchronized (TraceWriter.this) {
                begin("log", t);
                robot(robot);
                line.append(",\"text\":");
                JsonText.string(line, text);
                end();
            }
        }

        @Override
        public void programStopped(long t, String reason) {
            synchronized (TraceWriter.this) {
                begin("stopped", t);
                robot(robot);
                line.append(",\"reason\":");
                JsonText.string(line, reason);
                end();
            }
        }

        @Override
        public void planFound(long t, List<ItemPosition> waypoints, double lengthMm, int nodes) {
            synchronized (TraceWriter.this) {
                begin("plan", t);
                robot(robot);
                line.append(",\"waypoints\":[");
                for (int i = 0; i < waypoints.size(); i++) {
                    line.append(i == 0 ? "" : ",");
                    point(waypoints.get(i));
                }
                line.append("],\"lengthMm\":");
                JsonText.millimetres(line, lengthMm);
                line.append(",\"nodes\":").append(nodes);
                end();
            }
        }

        @Override
        public void planGaveUp(long t, String reason, int nodes) {
            synchronized (TraceWriter.this) {
                begin("giveup", t);
                robot(robot);
                line.append(",\"reason\":");
                JsonText.string(line, reason);
                line.append(",\"nodes\":").append(nodes);
                end();
            }
        }
    }
}
