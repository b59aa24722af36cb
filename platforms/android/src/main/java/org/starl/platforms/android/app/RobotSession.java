package org.starl.platforms.android.app;

import java.io.BufferedWriter;
import java.io.File;
import java.io.FileOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.io.OutputStreamWriter;
import java.nio.charset.StandardCharsets;
import java.util.List;
import org.starl.platforms.android.PhoneConfig;
import org.starl.platforms.android.PhoneRobot;
import org.starl.platforms.android.StarlAndroid;
import org.starl.platforms.irobotcreate.IRobotCreate;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.program.ProgramFactory;
import org.starl.runtime.time.Clock.TaskHandle;
import org.starl.runtime.trace.TraceSink;

/**
 * One run of the robot, as the phone app's service drives it: connect to the Create, start a
 * {@link PhoneRobot} that writes its trace to a file, tell its state, stop it (drive 0, then
 * passive) and end the trace. Free of Android classes: the Bluetooth connection comes from a
 * {@link Connector}, so the JVM tests put a fake Create behind it.
 *
 * <p>{@link #start} blocks while it connects: call it off the phone's main thread. Every
 * method may be called from any thread.
 */
public final class RobotSession {
    private static final long TICK_MICROS = 1_000_000;
    /** A peer counts as heard if a message of it arrived within this time. */
    static final long PEER_WINDOW_MICROS = 5_000_000;

    /** The serial line to the Create. */
    public interface CreateLink {
        /** Bytes from the Create. */
        InputStream in() throws IOException;

        /** Bytes to the Create. */
        OutputStream out() throws IOException;

        /** Ends the connection. */
        void close() throws IOException;
    }

    /** Opens the serial line to the Create's Bluetooth adapter. */
    @FunctionalInterface
    public interface Connector {
        /** Connects to the adapter at {@code bluetoothAddress}. */
        CreateLink connect(String bluetoothAddress) throws IOException;
    }

    private final Connector connector;
    private final TraceFiles traces;
    private final StarlAndroid.LineLog log;

    private final Object lock = new Object();
    private RobotStatus.State state = RobotStatus.State.STOPPED;
    private PhoneConfig config;
    private CreateLink link;
    private volatile PhoneRobot robot;
    private volatile PhoneTrace trace;
    private TaskHandle tick;
    private File traceFile;
    private volatile long lastFixMicros = -1;
    private volatile boolean active;
    private volatile boolean done;
    private volatile boolean failed;
    private volatile int peersHeard;
    private volatile String lastLine = "";

    /**
     * @param traceDirectory where each run's trace goes, as {@code robotID.jsonl} (the run
     *                       before it kept as {@code robotID.previous.jsonl})
     * @param log            receives every line the robot logs
     */
    public RobotSession(Connector connector, File traceDirectory, StarlAndroid.LineLog log) {
        this.connector = connector;
        this.traces = new TraceFiles(traceDirectory);
        this.log = log;
    }

    /**
     * Connects to the Create named in {@code config} and starts the robot; the program waits
     * for the first position fix. Does nothing if a robot runs already.
     *
     * @throws IOException if the Create cannot be reached or the trace cannot be written; the
     *                     session is then {@link RobotStatus.State#FAILED} with that reason
     */
    public void start(PhoneConfig config, ProgramFactory program) throws IOException {
        synchronized (lock) {
            if (state == RobotStatus.State.CONNECTING || robot != null) {
                return;
            }
            this.config = config;
            state = RobotStatus.State.CONNECTING;
            lastFixMicros = -1;
            active = done = failed = false;
            peersHeard = 0;
        }
        say("connecting to the Create at " + config.bluetooth());
        try {
            CreateLink opened = connector.connect(config.bluetooth());
            synchronized (lock) {
                if (state != RobotStatus.State.CONNECTING) {
                    close(opened); // stopped while connecting
                    return;
                }
                link = opened;
                File file = newTraceFile(config.id());
                IRobotCreate platform = new IRobotCreate();
                trace = new PhoneTrace(new BufferedWriter(new OutputStreamWriter(new FileOutputStream(file),
                        StandardCharsets.UTF_8)), config.id(), platform.name(), platform.defaults());
                traceFile = file;
                robot = new PhoneRobot(config, program, opened.in(), opened.out(), new Status(trace),
                        this::robotSaid);
                state = RobotStatus.State.WAITING_FOR_FIX;
                PhoneRobot running = robot;
                tick = robot.clock().schedulePeriodic(TICK_MICROS, TICK_MICROS, () -> tick(running));
            }
            say("connected; trace in " + traceFile);
        } catch (IOException | RuntimeException e) {
            String reason = e.getMessage() == null ? e.toString() : e.getMessage();
            fail(reason);
            throw e instanceof IOException ? (IOException) e : new IOException(reason, e);
        }
    }

    /**
     * Stops the robot for good: program and controller halt, the Create is driven at 0 and put
     * in passive mode, the trace ends with {@code reason}. Does nothing if no robot runs.
     */
    public void stop(String reason) {
        Running running;
        synchronized (lock) {
            if (state == RobotStatus.State.CONNECTING && robot == null) {
                state = RobotStatus.State.STOPPED; // start() closes the link when the connection is made
                return;
            }
            if (robot == null) {
                return;
            }
            running = takeRunning();
            state = RobotStatus.State.STOPPED;
        }
        running.halt(reason);
        say("stopped: the Create is passive");
    }

    /** Marks the session {@link RobotStatus.State#FAILED} for {@code reason} if no robot runs (a bad config, no program). */
    public void notStarted(String reason) {
        synchronized (lock) {
            if (robot != null || state == RobotStatus.State.CONNECTING) {
                return;
            }
            if (state != RobotStatus.State.FAILED) {
                state = RobotStatus.State.FAILED;
                lastLine = reason;
            }
        }
        log.line(reason);
    }

    /** The robot's state now. */
    public RobotStatus status() {
        synchronized (lock) {
            PhoneConfig c = config;
            if (c == null) {
                return new RobotStatus(state, -1, -1, 0, false, false, false, 0, 0, lastLine);
            }
            RobotStatus.State now = state;
            long age = -1;
            if (robot != null && lastFixMicros >= 0) {
                age = Math.max(0, (robot.clock().nowMicros() - lastFixMicros) / 1000);
            }
            if (robot != null) {
                now = lastFixMicros < 0 ? RobotStatus.State.WAITING_FOR_FIX
                        : age * 1000 > c.staleMicros() ? RobotStatus.State.HOLDING : RobotStatus.State.RUNNING;
            }
            return new RobotStatus(now, c.id(), age, c.staleMicros() / 1000, active, done, failed, peersHeard,
                    c.peers().size() - 1, lastLine);
        }
    }

    /** The current (or last) run's trace file, or null before the first run. */
    public File traceFile() {
        synchronized (lock) {
            return traceFile;
        }
    }

    private void fail(String reason) {
        Running running;
        synchronized (lock) {
            running = takeRunning();
            state = RobotStatus.State.FAILED;
        }
        running.halt("failed: " + reason);
        say(reason);
    }

    /** With the lock held: the parts of the run, which the session no longer holds. */
    private Running takeRunning() {
        Running running = new Running(robot, trace, link, tick);
        robot = null;
        trace = null;
        link = null;
        tick = null;
        return running;
    }

    /** What one run holds, taken out of the session to be stopped without the lock held (stopping takes seconds). */
    private final class Running {
        private final PhoneRobot robot;
        private final PhoneTrace trace;
        private final CreateLink link;
        private final TaskHandle tick;

        Running(PhoneRobot robot, PhoneTrace trace, CreateLink link, TaskHandle tick) {
            this.robot = robot;
            this.trace = trace;
            this.link = link;
            this.tick = tick;
        }

        /** Drive 0, passive, the trace ended, the link closed; each part only if there is one. */
        void halt(String reason) {
            if (tick != null) {
                tick.cancel();
            }
            if (robot != null) {
                robot.close();
            }
            if (trace != null) {
                if (robot != null) {
                    trace.finish(robot.clock().nowMicros(), reason);
                }
                trace.close();
            }
            close(link);
        }
    }

    private void close(CreateLink connection) {
        if (connection != null) {
            try {
                connection.close();
            } catch (IOException e) {
                say("closing the Bluetooth link: " + e.getMessage());
            }
        }
    }

    /** On the robot's clock: peers heard, and the trace pushed to the file. */
    private void tick(PhoneRobot running) {
        peersHeard = running.peersHeard().heardWithin(PEER_WINDOW_MICROS);
        PhoneTrace t = trace;
        if (t != null) {
            t.flush();
            if (t.failure() != null) {
                lastLine = t.failure();
            }
        }
    }

    /** A line of the robot's own: into the trace (on the robot's clock) and to the log. */
    private void robotSaid(String text) {
        PhoneRobot running = robot;
        if (running != null) {
            running.clock().execute(() -> {
                PhoneTrace t = trace;
                if (t != null) {
                    t.log(running.clock().nowMicros(), text);
                }
            });
        }
        say(text);
    }

    private void say(String text) {
        lastLine = text;
        log.line(text);
    }

    private File newTraceFile(int id) throws IOException {
        File directory = traces.directory();
        if (!directory.isDirectory() && !directory.mkdirs()) {
            throw new IOException("cannot make the trace directory " + directory);
        }
        File file = traces.current(id);
        File previous = traces.previous(id);
        if (file.exists() && (previous.exists() && !previous.delete() || !file.renameTo(previous))) {
            throw new IOException("cannot keep the last trace " + file + " as " + previous);
        }
        return file;
    }

    /** Passes the robot's events to the trace and keeps what the status shows. */
    private final class Status implements TraceSink {
        private final PhoneTrace trace;

        Status(PhoneTrace trace) {
            this.trace = trace;
        }

        @Override
        public void position(long t, ItemPosition p, double yawRad) {
            lastFixMicros = t;
            trace.position(t, p, yawRad);
        }

        @Override
        public void reachAvoid(long t, ItemPosition target, Obstacles unsafe) {
            trace.reachAvoid(t, target, unsafe);
        }

        @Override
        public void flags(long t, boolean a, boolean d, boolean f) {
            active = a;
            done = d;
            failed = f;
            trace.flags(t, a, d, f);
        }

        @Override
        public void planFound(long t, List<ItemPosition> waypoints, double lengthMm, int nodes) {
            trace.planFound(t, waypoints, lengthMm, nodes);
        }

        @Override
        public void planGaveUp(long t, String reason, int nodes) {
            trace.planGaveUp(t, reason, nodes);
        }

        @Override
        public void block(long t, String name) {
            trace.block(t, name);
        }

        @Override
        public void shared(long t, String name, int owner, Object value) {
            trace.shared(t, name, owner, value);
        }

        @Override
        public void log(long t, String text) {
            lastLine = text;
            trace.log(t, text);
        }

        @Override
        public void programStopped(long t, String reason) {
            lastLine = "program stopped: " + reason;
            trace.programStopped(t, reason);
        }
    }
}
