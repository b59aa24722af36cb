package org.starl.runtime.position;

import java.io.IOException;
import java.net.DatagramPacket;
import java.net.DatagramSocket;
import java.net.InetSocketAddress;
import java.net.SocketException;
import java.nio.charset.StandardCharsets;
import java.util.function.Consumer;
import org.starl.runtime.time.Clock;

/**
 * Receives a localisation server's UDP datagrams, each one or more lines of
 * {@link PositionFix} text, and hands the fixes of one named body to a listener on the
 * robot's clock, and those of every other body to another (or ignores them). Datagrams from
 * senders its {@link SourceFilter} does not believe are dropped unread; they and malformed
 * lines are counted. Whether a fix is plausible is for the listeners to judge
 * ({@link PlausibleTrack}): they run on the clock, where a body's fixes are judged in order.
 */
public final class PositionFeed implements AutoCloseable {
    private static final int MAX_DATAGRAM_BYTES = 65_507;

    private final DatagramSocket socket;
    private final String name;
    private final Clock clock;
    private final Consumer<PositionFix> listener;
    private final Consumer<PositionFix> others;
    private final Consumer<IOException> failure;
    private final SourceFilter sources;
    private final Thread receiver;
    private volatile long foreign;
    private volatile long malformed;
    private volatile long received;
    private volatile boolean closed;

    private PositionFeed(DatagramSocket socket, String name, SourceFilter sources, Clock clock,
                         Consumer<PositionFix> listener, Consumer<PositionFix> others, Consumer<IOException> failure) {
        this.socket = socket;
        this.sources = sources;
        this.name = name;
        this.clock = clock;
        this.listener = listener;
        this.others = others;
        this.failure = failure;
        this.receiver = new Thread(this::receiveLoop, "starl-position-feed");
        this.receiver.setDaemon(true);
    }

    /**
     * Binds {@code address} and starts receiving.
     *
     * @param name     the body whose fixes are wanted
     * @param clock    the robot's clock; {@code listener} runs as its task
     * @param listener receives each fix of {@code name}
     * @param failure  told (on the receiver thread) if the socket fails other than by {@link #close()}
     * @throws IOException if the address cannot be bound
     */
    public static PositionFeed open(InetSocketAddress address, String name, Clock clock,
                                    Consumer<PositionFix> listener, Consumer<IOException> failure) throws IOException {
        return open(address, name, clock, listener, fix -> { }, failure);
    }

    /**
     * As {@link #open(InetSocketAddress, String, Clock, Consumer, Consumer)}, and hands every
     * other body's fix to {@code others}, on the robot's clock too (the robot's neighbours).
     */
    public static PositionFeed open(InetSocketAddress address, String name, Clock clock,
                                    Consumer<PositionFix> listener, Consumer<PositionFix> others,
                                    Consumer<IOException> failure) throws IOException {
        return open(address, name, SourceFilter.ANY, clock, listener, others, failure);
    }

    /**
     * As {@link #open(InetSocketAddress, String, Clock, Consumer, Consumer, Consumer)}, reading
     * only the datagrams of senders that {@code sources} believes.
     */
    public static PositionFeed open(InetSocketAddress address, String name, SourceFilter sources, Clock clock,
                                    Consumer<PositionFix> listener, Consumer<PositionFix> others,
                                    Consumer<IOException> failure) throws IOException {
        PositionFeed feed = new PositionFeed(new DatagramSocket(address), name, sources, clock, listener, others,
                failure);
        feed.receiver.start();
        return feed;
    }

    /** The address the feed is bound to. */
    public InetSocketAddress localAddress() {
        return (InetSocketAddress) socket.getLocalSocketAddress();
    }

    /** Fixes of this feed's body received so far. */
    public long received() {
        return received;
    }

    /** Lines that were not a fix. */
    public long malformed() {
        return malformed;
    }

    /** Datagrams dropped unread because their sender is not a believed source. */
    public long foreign() {
        return foreign;
    }

    private void receiveLoop() {
        byte[] buffer = new byte[MAX_DATAGRAM_BYTES];
        DatagramPacket packet = new DatagramPacket(buffer, buffer.length);
        while (!closed) {
            try {
                packet.setLength(buffer.length);
                socket.receive(packet);
            } catch (SocketException e) {
                if (!closed) {
                    failure.accept(e);
                }
                return;
            } catch (IOException e) {
                if (!closed) {
                    failure.accept(e);
                }
                return;
            }
            if (!sources.accepts(packet.getAddress())) {
                foreign++;
                continue;
            }
            String text = new String(packet.getData(), packet.getOffset(), packet.getLength(), StandardCharsets.UTF_8);
            for (String line : text.split("\n")) {
                if (line.trim().isEmpty()) {
                    continue;
                }
                PositionFix fix = PositionFix.parse(line);
                if (fix == null) {
                    malformed++;
                } else if (fix.name().equals(name)) {
                    received++;
                    clock.execute(() -> listener.accept(fix));
                } else {
                    clock.execute(() -> others.accept(fix));
                }
            }
        }
    }

    /** Stops receiving and closes the socket. */
    @Override
    public void close() {
        closed = true;
        socket.close();
    }
}
