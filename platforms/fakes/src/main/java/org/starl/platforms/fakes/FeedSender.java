package org.starl.platforms.fakes;

import java.io.IOException;
import java.net.DatagramPacket;
import java.net.DatagramSocket;
import java.net.InetSocketAddress;
import java.net.SocketException;
import java.nio.charset.StandardCharsets;
import java.util.List;
import java.util.function.Supplier;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.position.PositionFix;
import org.starl.runtime.time.Clock;
import org.starl.runtime.util.Lists;

/**
 * A localisation server for one fake robot: sends the fake's true pose as a position fix
 * ({@code NAME X Y Z YAW}, the feed's line format) to the feed ports of {@code starl run} every
 * {@link #PERIOD_MICROS}, on the fake's clock: to its own robot's, which learns where it is, and
 * to the other robots', which see it as a neighbour. Without a motion-capture system, this is
 * what tells the robots where they are.
 */
public final class FeedSender implements AutoCloseable {
    /** 20 Hz: within the 10–50 Hz a feed should send at. */
    public static final long PERIOD_MICROS = 50_000;

    private final DatagramSocket socket;
    private final List<InetSocketAddress> to;
    private final String name;
    private final Supplier<Pose> pose;
    private Clock.TaskHandle task;
    private volatile long sent;
    private volatile IOException lastError;

    /** Fixes of the body {@code name}, at {@code pose}, to each of {@code to}. */
    public FeedSender(List<InetSocketAddress> to, String name, Supplier<Pose> pose) throws SocketException {
        this.socket = new DatagramSocket();
        this.to = Lists.copyOf(to);
        this.name = name;
        this.pose = pose;
    }

    /** Starts sending on {@code clock}. */
    public synchronized void start(Clock clock) {
        if (task == null) {
            task = clock.schedulePeriodic(0, PERIOD_MICROS, this::sendOne);
        }
    }

    /** Fixes sent so far (one per target). */
    public long sent() {
        return sent;
    }

    /** Why the last send failed (nobody listens yet is no failure for UDP), or null. */
    public IOException lastError() {
        return lastError;
    }

    private void sendOne() {
        Pose now = pose.get();
        byte[] line = (new PositionFix(name, now.position(), now.yawRad()).format() + "\n")
                .getBytes(StandardCharsets.UTF_8);
        for (InetSocketAddress target : to) {
            try {
                socket.send(new DatagramPacket(line, line.length, target));
                sent++;
            } catch (IOException e) {
                lastError = e;
            }
        }
    }

    @Override
    public synchronized void close() {
        if (task != null) {
            task.cancel();
        }
        socket.close();
    }
}
