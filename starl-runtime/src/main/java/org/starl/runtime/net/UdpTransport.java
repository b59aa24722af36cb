package org.starl.runtime.net;

import java.io.IOException;
import java.net.DatagramPacket;
import java.net.DatagramSocket;
import java.net.InetSocketAddress;
import java.net.MulticastSocket;
import java.net.SocketAddress;
import java.util.Arrays;
import java.util.Map;
import java.util.Objects;
import java.util.SortedMap;
import java.util.concurrent.ArrayBlockingQueue;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.function.Consumer;
import org.starl.runtime.time.Clock;

/**
 * The {@link Transport} of a real robot: UDP, unicast to a list of participants or to a
 * multicast group ({@link UdpConfig}).
 *
 * <p>Two daemon threads keep the program loop off the network. The receiver thread reads
 * datagrams into a bounded queue and has the clock drain it, so the receiver always runs on
 * the robot's clock; the sender thread takes datagrams from a bounded queue and sends them,
 * so {@link #send} and {@link #broadcast} never block. A full queue drops the datagram and
 * counts it, as the network itself would.
 *
 * <p>The clock must accept {@link Clock#execute} from other threads, as {@link
 * org.starl.runtime.time.WallClock} does.
 */
public final class UdpTransport implements Transport {
    /** How many received datagrams one clock task hands on before letting other tasks run. */
    private static final int DRAIN_BATCH = 64;
    /** How long {@link #close()} waits for each thread to end. */
    private static final long JOIN_TIMEOUT_MS = 2_000;

    private final UdpConfig config;
    private final Clock clock;
    private final DatagramSocket socket;
    private final BlockingQueue<byte[]> inbox;
    private final BlockingQueue<Outgoing> outbox;
    private final AtomicBoolean drainScheduled = new AtomicBoolean();
    private final TransportCounters counters = new TransportCounters();
    private final Thread receiverThread;
    private final Thread senderThread;
    private volatile SortedMap<Integer, InetSocketAddress> participants;
    private volatile Consumer<byte[]> receiver;
    private volatile boolean closed;

    private UdpTransport(UdpConfig config, Clock clock, DatagramSocket socket) {
        this.config = config;
        this.clock = clock;
        this.socket = socket;
        this.participants = config.participants();
        this.inbox = new ArrayBlockingQueue<>(config.receiveQueueCapacity());
        this.outbox = new ArrayBlockingQueue<>(config.sendQueueCapacity());
        this.receiverThread = daemon(this::receiveLoop, "starl-udp-receive-" + config.selfId());
        this.senderThread = daemon(this::sendLoop, "starl-udp-send-" + config.selfId());
    }

    /**
     * Binds the socket (and joins the multicast group, if any) and starts both threads.
     *
     * @param clock the robot's clock, on which the receiver will run
     * @throws IOException if the address cannot be bound or the group cannot be joined
     */
    public static UdpTransport open(UdpConfig config, Clock clock) throws IOException {
        Objects.requireNonNull(config, "config");
        Objects.requireNonNull(clock, "clock");
        DatagramSocket socket = config.isMulticast() ? openMulticast(config) : new DatagramSocket(config.bindAddress());
        UdpTransport transport = new UdpTransport(config, clock, socket);
        transport.receiverThread.start();
        transport.senderThread.start();
        return transport;
    }

    private static DatagramSocket openMulticast(UdpConfig config) throws IOException {
        MulticastSocket socket = new MulticastSocket(config.bindAddress());
        try {
            if (config.multicastInterface() != null) {
                socket.setNetworkInterface(config.multicastInterface());
            }
            socket.joinGroup(config.multicastGroup(), config.multicastInterface());
            return socket;
        } catch (IOException | RuntimeException e) {
            socket.close();
            throw e;
        }
    }

    private static Thread daemon(Runnable loop, String name) {
        Thread thread = new Thread(loop, name);
        thread.setDaemon(true);
        return thread;
    }

    /** The address and port the socket is bound to: how a participant bound to port 0 learns its port. */
    public InetSocketAddress localAddress() {
        return (InetSocketAddress) socket.getLocalSocketAddress();
    }

    /** The configuration this transport was opened with. */
    public UdpConfig config() {
        return config;
    }

    /**
     * Replaces the participant addresses (for example once every robot has bound its port).
     * Safe from any thread; datagrams already queued keep their destination.
     */
    public void setParticipants(Map<Integer, InetSocketAddress> newParticipants) {
        this.participants = UdpConfig.sortedCopy(newParticipants);
    }

    /** The participant addresses in use, in id order. */
    public SortedMap<Integer, InetSocketAddress> participants() {
        return participants;
    }

    @Override
    public int selfId() {
        return config.selfId();
    }

    @Override
    public void send(int peerId, byte[] datagram) {
        Objects.requireNonNull(datagram, "datagram");
        InetSocketAddress address = participants.get(peerId);
        if (address == null) {
            counters.dropped();
            return;
        }
        enqueue(datagram.clone(), address);
    }

    @Override
    public void broadcast(byte[] datagram) {
        Objects.requireNonNull(datagram, "datagram");
        // One copy for all destinations: the sender thread only reads it.
        byte[] bytes = datagram.clone();
        if (config.isMulticast()) {
            enqueue(bytes, config.multicastGroup());
            return;
        }
        for (Map.Entry<Integer, InetSocketAddress> peer : participants.entrySet()) {
            if (peer.getKey() != config.selfId()) {
                enqueue(bytes, peer.getValue());
            }
        }
    }

    @Override
    public void setReceiver(Consumer<byte[]> receiver) {
        this.receiver = receiver;
    }

    @Override
    public TransportStats stats() {
        return counters.snapshot();
    }

    /**
     * Stops both threads, waiting briefly for them, and closes the socket. Datagrams still
     * queued are dropped and counted. Closing twice does nothing.
     */
    @Override
    public void close() {
        if (closed) {
            return;
        }
        closed = true;
        // Closing the socket is what wakes the receiver thread from receive().
        socket.close();
        senderThread.interrupt();
        joinQuietly(receiverThread);
        joinQuietly(senderThread);
        counters.dropped(inbox.size() + outbox.size());
        inbox.clear();
        outbox.clear();
    }

    private static void joinQuietly(Thread thread) {
        if (thread == Thread.currentThread()) {
            return;
        }
        try {
            thread.join(JOIN_TIMEOUT_MS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    private void enqueue(byte[] datagram, InetSocketAddress destination) {
        if (closed || datagram.length > config.maxDatagramBytes() || !outbox.offer(new Outgoing(datagram, destination))) {
            counters.dropped();
        }
    }

    private void sendLoop() {
        while (!closed) {
            Outgoing next;
            try {
                next = outbox.take();
            } catch (InterruptedException e) {
                return;
            }
            try {
                socket.send(new DatagramPacket(next.datagram(), next.datagram().length, next.destination()));
                counters.sent();
            } catch (IOException | RuntimeException e) {
                // An unreachable or unroutable peer costs this datagram only.
                counters.dropped();
            }
        }
    }

    private void receiveLoop() {
        // One byte more than the limit, so that an oversized datagram shows as such instead of
        // being silently cut to a length that might pass for a frame's.
        byte[] buffer = new byte[config.maxDatagramBytes() + 1];
        DatagramPacket packet = new DatagramPacket(buffer, buffer.length);
        while (!closed && !socket.isClosed()) {
            try {
                packet.setLength(buffer.length);
                socket.receive(packet);
            } catch (IOException e) {
                continue;
            }
            if (packet.getLength() > config.maxDatagramBytes()) {
                counters.dropped();
                continue;
            }
            if (!inbox.offer(Arrays.copyOf(buffer, packet.getLength()))) {
                counters.dropped();
                continue;
            }
            scheduleDrain();
        }
    }

    private void scheduleDrain() {
        if (drainScheduled.compareAndSet(false, true)) {
            try {
                clock.execute(this::drain);
            } catch (RuntimeException e) {
                // The clock was shut down: nothing will run the receiver any more.
                drainScheduled.set(false);
                counters.dropped(inbox.size());
                inbox.clear();
            }
        }
    }

    /** Runs on the clock: hands queued datagrams to the receiver. */
    private void drain() {
        // Cleared before polling, so a datagram queued after the last poll schedules a new drain.
        drainScheduled.set(false);
        try {
            for (int i = 0; i < DRAIN_BATCH; i++) {
                byte[] datagram = inbox.poll();
                if (datagram == null) {
                    return;
                }
                deliver(datagram);
            }
        } finally {
            if (!inbox.isEmpty()) {
                scheduleDrain();
            }
        }
    }

    private void deliver(byte[] datagram) {
        Consumer<byte[]> target = receiver;
        if (closed || target == null) {
            counters.dropped();
            return;
        }
        counters.received();
        target.accept(datagram);
    }

    private record Outgoing(byte[] datagram, SocketAddress destination) {
    }
}
