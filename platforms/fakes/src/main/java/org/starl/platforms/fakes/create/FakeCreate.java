package org.starl.platforms.fakes.create;

import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.util.ArrayList;
import java.util.List;
import org.starl.platforms.irobotcreate.control.CreateKinematics;
import org.starl.platforms.irobotcreate.CreateModel;
import org.starl.platforms.irobotcreate.driver.CreateDriver;
import org.starl.platforms.irobotcreate.driver.OiMode;
import org.starl.platforms.irobotcreate.driver.OpenInterface;
import org.starl.platforms.irobotcreate.driver.SensorFrame;
import org.starl.platforms.irobotcreate.driver.SensorPacket;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.platform.Disturbance;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.Clock;
import org.starl.runtime.util.Lists;

/**
 * A Create that is not there: it speaks the Open Interface on the far end of a pair of
 * streams, so a {@link CreateDriver} can be tested against a real peer, over pipes or a
 * pseudo-terminal. It runs the interface; the {@link OiCommandParser} frames the bytes into
 * commands and {@link FakeCreateSensors} is what the body senses.
 *
 * <p>It parses the commands the driver sends and keeps the OI mode as the robot does (Start
 * gives passive; Safe and Full need a started interface; Reset and Stop give off; drive
 * commands move the wheels only in safe and full mode; a wheel drop in safe mode stops the
 * robot and falls back to passive). Every 15 ms of its {@link Clock} it steps a
 * {@link CreateModel} and, if a stream was asked for and is not paused, writes a stream
 * frame. Sensors and Query List are answered at once with the data bytes of the packets.
 *
 * <p>Distance and angle count what the wheels did since they were last sent, in whole mm
 * and degrees, the fractions carried over; encoder counts are the wheels' travel at 508.8
 * counts per turn of a 72 mm wheel (Create 2). Commands it does not model (songs, LEDs, ...)
 * are parsed for their length and ignored; a byte that is no opcode is skipped.
 *
 * <p>Threading: everything runs on the clock's tasks. Bytes from the driver arrive either
 * through {@link #pumpInput()} (on a manual clock: call it from a task) or through a reader
 * thread ({@link #startReader}) that hands them to the clock. The state accessors may be
 * called from any thread. An {@link Observer} hears of mode changes and drive commands as
 * they are acted on.
 *
 * <p>Its length is one concept, the robot's side of the Open Interface (its modes, its
 * packets and the answers to them); the framing of bytes and the sensed values are apart.
 */
public final class FakeCreate implements AutoCloseable {
    /**
     * Hears what the fake Create does, under its lock (on its clock's thread, or on the
     * caller's of {@link #dropWheel}): it must return quickly and must not call back into the
     * fake's commands.
     */
    public interface Observer {
        /** The Open Interface mode went from {@code before} to {@code after}. */
        default void modeChanged(OiMode before, OiMode after) {
        }

        /** A drive command was acted on: the wheels are asked for these speeds, mm/s. */
        default void driven(int leftMmPerS, int rightMmPerS) {
        }

        /** A drive command came in {@code mode}, which does not drive (off or passive), and was ignored. */
        default void driveIgnored(OiMode mode) {
        }
    }

    private static final Observer NOBODY = new Observer() { };

    /** Millimetres of wheel travel per encoder count: a 72 mm wheel, 508.8 counts per turn. */
    public static final double MM_PER_ENCODER_COUNT = Math.PI * 72 / 508.8;
    /** The battery's capacity, mAh. */
    public static final int CAPACITY_MAH = 2700;

    private final Clock clock;
    private final CreateModel model;
    private final RandomSource noise;
    private final InputStream fromDriver;
    private final OutputStream toDriver;
    private final byte[] inputBuffer = new byte[1024];
    private final OiCommandParser parser = new OiCommandParser(this::execute);
    private final FakeCreateSensors sensors;

    private OiMode mode = OiMode.OFF;
    private Observer observer = NOBODY;
    private List<SensorPacket> streamed = Lists.of();
    private boolean paused;
    private Clock.TaskHandle ticker;
    private long lastTickMicros;
    private int requestedVelocity;
    private int requestedRadius;
    private int requestedRight;
    private int requestedLeft;
    private long framesSent;
    private long repliesSent;
    private long commandsIgnored;
    private volatile IOException ioError;
    private volatile boolean closed;

    /**
     * A fake Create driving {@code model} (stepped with {@code noise}), reading commands from
     * {@code fromDriver} and writing frames and replies to {@code toDriver}.
     */
    public FakeCreate(Clock clock, CreateModel model, RandomSource noise, InputStream fromDriver, OutputStream toDriver) {
        this.clock = clock;
        this.model = model;
        this.noise = noise;
        this.fromDriver = fromDriver;
        this.toDriver = toDriver;
        this.sensors = new FakeCreateSensors(model);
    }

    /** Tells {@code newObserver} from now on what the robot does (one observer at a time). */
    public synchronized void observe(Observer newObserver) {
        observer = newObserver == null ? NOBODY : newObserver;
    }

    /** Starts the robot's 15 ms cycle: physics, then a stream frame if one is due. */
    public synchronized void start() {
        if (ticker == null) {
            lastTickMicros = clock.nowMicros();
            ticker = clock.schedulePeriodic(OpenInterface.STREAM_PERIOD_MICROS, OpenInterface.STREAM_PERIOD_MICROS,
                    this::tick);
        }
    }

    /**
     * Parses whatever the driver has sent and is available, without blocking. Call it on the
     * clock's thread.
     *
     * @return the number of bytes read
     */
    public int pumpInput() throws IOException {
        int total = 0;
        int available = fromDriver.available();
        while (available > 0) {
            int n = fromDriver.read(inputBuffer, 0, Math.min(available, inputBuffer.length));
            if (n <= 0) {
                break;
            }
            accept(inputBuffer, 0, n);
            total += n;
            available = fromDriver.available();
        }
        return total;
    }

    /** Reads commands on a daemon thread of its own and hands them to the clock, until the stream ends. */
    public void startReader(String threadName) {
        Thread reader = new Thread(() -> {
            byte[] buffer = new byte[1024];
            try {
                while (!closed) {
                    int n = fromDriver.read(buffer);
                    if (n < 0) {
                        break;
                    }
                    byte[] copy = new byte[n];
                    System.arraycopy(buffer, 0, copy, 0, n);
                    clock.execute(() -> accept(copy, 0, copy.length));
                }
            } catch (IOException e) {
                if (!closed) {
                    ioError = e;
                }
            }
        }, threadName);
        reader.setDaemon(true);
        reader.start();
    }

    /** Parses {@code count} bytes of commands. */
    public synchronized void accept(byte[] data, int offset, int count) {
        for (int i = offset; i < offset + count; i++) {
            parser.accept(data[i] & 0xff);
        }
    }

    // ---- the robot's state, for tests ----------------------------------------------------

    /** The Open Interface mode. */
    public synchronized OiMode mode() {
        return mode;
    }

    /** Where the robot really is. */
    public synchronized Pose truePose() {
        return model.pose();
    }

    /** The packets being streamed (empty if none). */
    public synchronized List<SensorPacket> streamedPackets() {
        return streamed;
    }

    /** Stream frames written so far. */
    public synchronized long framesSent() {
        return framesSent;
    }

    /** Sensors and Query List replies written so far. */
    public synchronized long repliesSent() {
        return repliesSent;
    }

    /** Bytes skipped because they were no opcode. */
    public synchronized long bytesSkipped() {
        return parser.bytesSkipped();
    }

    /** Commands parsed but not acted on: drive commands outside safe and full mode, commands before Start. */
    public synchronized long commandsIgnored() {
        return commandsIgnored;
    }

    /** Why writing or reading failed, or null. */
    public IOException ioError() {
        return ioError;
    }

    /** Presses or releases the bumpers (packet 7 reports them). */
    public synchronized void setBumps(boolean left, boolean right) {
        sensors.setBumps(left, right);
    }

    /** Lifts a wheel off the floor: in safe mode the robot stops and falls back to passive. */
    public synchronized void dropWheel() {
        sensors.dropWheel();
        if (mode == OiMode.SAFE) {
            model.stop();
            enter(OiMode.PASSIVE);
        }
    }

    /** Stops the cycle and closes both streams. */
    @Override
    public void close() {
        closed = true;
        synchronized (this) {
            if (ticker != null) {
                ticker.cancel();
            }
        }
        try {
            toDriver.close();
        } catch (IOException e) {
            // Closing anyway.
        }
        try {
            fromDriver.close();
        } catch (IOException e) {
            // Closing anyway.
        }
    }

    // ---- the cycle ----------------------------------------------------------------------

    private synchronized void tick() {
        long now = clock.nowMicros();
        double dtS = Math.min(0.1, Math.max(0, (now - lastTickMicros) / 1e6));
        lastTickMicros = now;
        model.step(dtS, Disturbance.NONE, noise);
        sensors.stepped(dtS);
        if (!streamed.isEmpty() && !paused && mode != OiMode.OFF) {
            send(OpenInterface.streamFrame(read(streamed)));
            framesSent++;
        }
    }

    /** The values of {@code packets} now; reading distance and angle resets them. */
    private SensorFrame read(List<SensorPacket> packets) {
        SensorFrame.Builder frame = SensorFrame.builder();
        for (SensorPacket packet : packets) {
            frame.put(packet, value(packet));
        }
        return frame.build();
    }

    /** The interface's own packets here, the body's from {@link FakeCreateSensors}. */
    private int value(SensorPacket packet) {
        switch (packet) {
            case OI_MODE:
                return mode.code();
            case STREAM_PACKET_COUNT:
                return streamed.size();
            case REQUESTED_VELOCITY:
                return requestedVelocity;
            case REQUESTED_RADIUS:
                return requestedRadius;
            case REQUESTED_RIGHT_VELOCITY:
                return requestedRight;
            case REQUESTED_LEFT_VELOCITY:
                return requestedLeft;
            default:
                return sensors.value(packet);
        }
    }

    private void send(byte[] bytes) {
        try {
            toDriver.write(bytes);
            toDriver.flush();
        } catch (IOException e) {
            if (!closed) {
                ioError = e;
            }
            streamed = Lists.of();
        }
    }

    // ---- acting on commands ---------------------------------------------------------------

    /** Called by the parser with each whole command, under this object's lock. */
    private void execute(byte[] command, int length) {
        int opcode = command[0] & 0xff;
        if (opcode == OpenInterface.START) {
            enter(OiMode.PASSIVE);
            return;
        }
        if (mode == OiMode.OFF) {
            commandsIgnored++;
            return;
        }
        switch (opcode) {
            case OpenInterface.SAFE:
            case 130: // Control, the Create 1's old name for safe mode
                enter(OiMode.SAFE);
                sensors.clearWheelDrops();
                break;
            case OpenInterface.FULL:
                enter(OiMode.FULL);
                break;
            case OpenInterface.RESET:
            case OpenInterface.STOP:
                enter(OiMode.OFF);
                model.stop();
                streamed = Lists.of();
                break;
            case OpenInterface.DRIVE:
                drive(OpenInterface.int16(command[1], command[2]), OpenInterface.int16(command[3], command[4]));
                break;
            case OpenInterface.DRIVE_DIRECT:
                driveDirect(OpenInterface.int16(command[1], command[2]), OpenInterface.int16(command[3], command[4]));
                break;
            case OpenInterface.SENSORS:
                reply(ids(command, 1, 1));
                break;
            case OpenInterface.QUERY_LIST:
                reply(ids(command, 2, command[1] & 0xff));
                break;
            case OpenInterface.STREAM:
                streamed = Lists.copyOf(ids(command, 2, command[1] & 0xff));
                paused = false;
                break;
            case OpenInterface.PAUSE_RESUME_STREAM:
                paused = command[1] == 0;
                break;
            default:
                commandsIgnored++;
                break;
        }
    }

    private void enter(OiMode next) {
        OiMode before = mode;
        mode = next;
        if (before != next) {
            observer.modeChanged(before, next);
        }
    }

    private static List<SensorPacket> ids(byte[] command, int from, int count) {
        List<SensorPacket> packets = new ArrayList<>();
        for (int i = from; i < from + count; i++) {
            SensorPacket packet = SensorPacket.byId(command[i] & 0xff);
            if (packet != null) {
                packets.add(packet);
            }
        }
        return packets;
    }

    private void reply(List<SensorPacket> packets) {
        SensorFrame frame = read(packets);
        byte[] bytes = new byte[OpenInterface.replySize(packets)];
        int at = 0;
        for (SensorPacket packet : packets) {
            packet.encode(frame.value(packet), bytes, at);
            at += packet.size();
        }
        send(bytes);
        repliesSent++;
    }

    private void drive(int velocity, int radius) {
        if (!mode.drives()) {
            commandsIgnored++;
            observer.driveIgnored(mode);
            return;
        }
        requestedVelocity = velocity;
        requestedRadius = radius;
        double halfAxle = model.settings().axleMm() / 2;
        int v = Math.max(-500, Math.min(500, velocity));
        if (radius == (short) OpenInterface.RADIUS_STRAIGHT || radius == OpenInterface.RADIUS_STRAIGHT_ALT) {
            model.straight(v);
        } else if (radius == OpenInterface.RADIUS_COUNTER_CLOCKWISE) {
            model.turn(v / halfAxle);
        } else if (radius == OpenInterface.RADIUS_CLOCKWISE) {
            model.turn(-v / halfAxle);
        } else {
            model.curve(v, radius);
        }
        CreateKinematics.Wheels wheels = lastWheels(v, radius, halfAxle);
        requestedLeft = (int) Math.round(wheels.leftMmPerS());
        requestedRight = (int) Math.round(wheels.rightMmPerS());
        observer.driven(requestedLeft, requestedRight);
    }

    private CreateKinematics.Wheels lastWheels(int v, int radius, double halfAxle) {
        CreateKinematics kinematics = model.kinematics();
        if (radius == (short) OpenInterface.RADIUS_STRAIGHT || radius == OpenInterface.RADIUS_STRAIGHT_ALT) {
            return kinematics.straight(v);
        } else if (radius == OpenInterface.RADIUS_COUNTER_CLOCKWISE) {
            return kinematics.turn(v / halfAxle);
        } else if (radius == OpenInterface.RADIUS_CLOCKWISE) {
            return kinematics.turn(-v / halfAxle);
        }
        return kinematics.curve(v, radius);
    }

    private void driveDirect(int right, int left) {
        if (!mode.drives()) {
            commandsIgnored++;
            observer.driveIgnored(mode);
            return;
        }
        requestedRight = Math.max(-500, Math.min(500, right));
        requestedLeft = Math.max(-500, Math.min(500, left));
        model.driveWheels(requestedLeft, requestedRight);
        observer.driven(requestedLeft, requestedRight);
    }
}
