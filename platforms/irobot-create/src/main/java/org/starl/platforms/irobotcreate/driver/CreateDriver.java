package org.starl.platforms.irobotcreate.driver;

import java.io.InputStream;
import java.io.OutputStream;
import java.io.UncheckedIOException;
import org.starl.platforms.irobotcreate.control.CreateKinematics;

/**
 * A real (or fake) Create on a pair of streams (a desktop serial port, an Android Bluetooth
 * socket, a pipe): its {@link CreateMotionDriver} and its {@link CreateSensorReader} over one
 * {@link OiCommandPort}, opened and closed together.
 */
public final class CreateDriver implements AutoCloseable {
    private final OiCommandPort commands;
    private final CreateMotionDriver motion;
    private final CreateSensorReader sensors;
    private boolean closed;

    /** A driver for a Create with {@code kinematics}, reading from {@code in} and writing to {@code out}. */
    public CreateDriver(InputStream in, OutputStream out, CreateKinematics kinematics) {
        this.commands = new OiCommandPort(out);
        this.motion = new CreateMotionDriver(commands, kinematics);
        this.sensors = new CreateSensorReader(in, commands);
    }

    /** The commands that move the robot: its modes and wheels. */
    public CreateMotionDriver motion() {
        return motion;
    }

    /** What the robot reports: streams, queries, odometry. */
    public CreateSensorReader sensors() {
        return sensors;
    }

    /**
     * Stops the robot (if the link still works), closes both streams and ends the reader
     * thread. Replies still awaited complete exceptionally.
     */
    @Override
    public synchronized void close() {
        if (closed) {
            return;
        }
        closed = true;
        try {
            motion.stop();
        } catch (UncheckedIOException e) {
            // The link is already gone; nothing more to stop.
        }
        // The reader first: it then takes the end of its stream for the close it is, not for a failure.
        sensors.close();
        commands.close();
    }
}
