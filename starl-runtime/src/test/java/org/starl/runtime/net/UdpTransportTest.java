package org.starl.runtime.net;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.net.DatagramPacket;
import java.net.DatagramSocket;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.MulticastSocket;
import java.net.NetworkInterface;
import java.net.SocketTimeoutException;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import java.util.function.BooleanSupplier;
import java.util.function.Predicate;
import java.util.function.Supplier;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.starl.runtime.time.WallClock;

/** Real sockets on 127.0.0.1, ephemeral ports; every wait is bounded by {@link #WAIT_MS}. */
@Timeout(20)
class UdpTransportTest {
    private static final int GROUP = 12;
    private static final GroupKey KEY = GroupKey.fromPassphrase("udp transport test group");
    private static final InetAddress LOOPBACK = InetAddress.getLoopbackAddress();
    private static final long WAIT_MS = 3_000;

    private final List<AutoCloseable> resources = new ArrayList<>();
    /** Measures deadlines and paces polling: the test's only source of time. */
    private final WallClock timer = closing(new WallClock("udp-test-timer", e -> { }));

    private <T extends AutoCloseable> T closing(T resource) {
        resources.add(resource);
        return resource;
    }

    @AfterEach
    void closeEverything() throws Exception {
        for (int i = resources.size() - 1; i >= 0; i--) {
            resources.get(i).close();
        }
    }

    /** One message as a handler saw it, with the thread it ran on. */
    private record Received(int senderId, String text, String thread) {
    }

    /** A robot: its clock, its transport and its messenger, with what its handler received. */
    private final class Robot {
        final int id;
        final WallClock clock;
        final UdpTransport transport;
        final BlockingQueue<Received> inbox = new LinkedBlockingQueue<>();
        Messenger messenger;

        Robot(int id, UdpConfig config, GroupKey key) throws Exception {
            this.id = id;
            this.clock = closing(new WallClock("udp-robot-" + id, e -> { }));
            this.transport = closing(UdpTransport.open(config, clock));
            // Messenger state belongs to the clock thread: build and subscribe it there.
            onClock(() -> {
                messenger = new Messenger(transport, new FrameCodec(GROUP, key, id), 0);
                messenger.subscribe(MessageKind.DSM_UPDATE, (sender, payload) -> inbox.add(new Received(
                        sender, new String(payload, StandardCharsets.UTF_8), Thread.currentThread().getName())));
                return null;
            });
        }

        <T> T onClock(Supplier<T> task) throws Exception {
            CompletableFuture<T> result = new CompletableFuture<>();
            clock.execute(() -> result.complete(task.get()));
            return result.get(WAIT_MS, TimeUnit.MILLISECONDS);
        }

        void broadcast(String text) throws Exception {
            onClock(() -> {
                messenger.broadcast(MessageKind.DSM_UPDATE, text.getBytes(StandardCharsets.UTF_8));
                return null;
            });
        }

        void send(int peerId, String text) throws Exception {
            onClock(() -> {
                messenger.send(peerId, MessageKind.DSM_UPDATE, text.getBytes(StandardCharsets.UTF_8));
                return null;
            });
        }

        MessengerStats stats() throws Exception {
            return onClock(() -> messenger.stats());
        }

        Received next() throws InterruptedException {
            Received received = inbox.poll(WAIT_MS, TimeUnit.MILLISECONDS);
            assertThat(received).as("a message at robot %d within %d ms", id, WAIT_MS).isNotNull();
            return received;
        }

        MessengerStats awaitStats(Predicate<MessengerStats> condition) throws Exception {
            awaitTrue(() -> {
                try {
                    return condition.test(stats());
                } catch (Exception e) {
                    throw new AssertionError(e);
                }
            });
            return stats();
        }
    }

    private static UdpConfig unicastOnLoopback(int id) {
        return UdpConfig.unicast(id, new InetSocketAddress(LOOPBACK, 0), Map.of());
    }

    /** Robots bound to ephemeral ports, then told each other's addresses (and any extra ones). */
    private List<Robot> robots(int count, Map<Integer, InetSocketAddress> extra) throws Exception {
        List<Robot> robots = new ArrayList<>();
        Map<Integer, InetSocketAddress> addresses = new TreeMap<>(extra);
        for (int id = 1; id <= count; id++) {
            Robot robot = new Robot(id, unicastOnLoopback(id), KEY);
            robots.add(robot);
            addresses.put(id, robot.transport.localAddress());
        }
        for (Robot robot : robots) {
            robot.transport.setParticipants(addresses);
        }
        return robots;
    }

    /** Polls {@code condition} until it holds, pausing on the timer clock; fails after {@link #WAIT_MS}. */
    private void awaitTrue(BooleanSupplier condition) throws InterruptedException {
        long deadlineMicros = timer.nowMicros() + WAIT_MS * 1_000;
        while (!condition.getAsBoolean()) {
            assertThat(timer.nowMicros()).as("condition still false after %d ms", WAIT_MS).isLessThan(deadlineMicros);
            CountDownLatch pause = new CountDownLatch(1);
            timer.schedule(5_000, pause::countDown);
            pause.await(WAIT_MS, TimeUnit.MILLISECONDS);
        }
    }

    private DatagramSocket plainSocket() throws IOException {
        DatagramSocket socket = closing(new DatagramSocket(new InetSocketAddress(LOOPBACK, 0)));
        socket.setSoTimeout((int) WAIT_MS);
        return socket;
    }

    private static byte[] receiveOne(DatagramSocket socket) throws IOException {
        DatagramPacket packet = new DatagramPacket(new byte[2_000], 2_000);
        socket.receive(packet);
        return Arrays.copyOf(packet.getData(), packet.getLength());
    }

    private static void sendRaw(DatagramSocket socket, byte[] datagram, InetSocketAddress to) throws IOException {
        socket.send(new DatagramPacket(datagram, datagram.length, to));
    }

    @Test
    void threeRobotsExchangeMessagesAndHandlersRunOnTheirClocks() throws Exception {
        List<Robot> robots = robots(3, Map.of());
        Robot one = robots.get(0);
        Robot two = robots.get(1);
        Robot three = robots.get(2);

        one.broadcast("from one");
        assertThat(two.next()).isEqualTo(new Received(1, "from one", "udp-robot-2"));
        assertThat(three.next()).isEqualTo(new Received(1, "from one", "udp-robot-3"));
        three.send(2, "three to two");
        assertThat(two.next()).isEqualTo(new Received(3, "three to two", "udp-robot-2"));
        two.broadcast("from two");
        assertThat(one.next().text()).isEqualTo("from two");
        assertThat(three.next().text()).isEqualTo("from two");

        assertThat(one.stats().sent()).isEqualTo(1);
        assertThat(two.awaitStats(s -> s.transport().sent() == 2).accepted()).isEqualTo(2);
        assertThat(three.stats().transport().received()).isEqualTo(2);
        assertThat(one.inbox).isEmpty();
    }

    @Test
    void aForgedAndAReplayedDatagramAreRejectedAndCounted() throws Exception {
        DatagramSocket spy = plainSocket();
        List<Robot> robots = robots(2, Map.of(9, (InetSocketAddress) spy.getLocalSocketAddress()));
        Robot one = robots.get(0);
        Robot two = robots.get(1);
        InetSocketAddress twoAddress = two.transport.localAddress();

        one.broadcast("genuine");
        assertThat(two.next().text()).isEqualTo("genuine");
        byte[] captured = receiveOne(spy);
        sendRaw(spy, captured, twoAddress);
        byte[] forged = new FrameCodec(GROUP, GroupKey.fromPassphrase("a guessed passphrase"), 1)
                .encode(MessageKind.DSM_UPDATE, 1L << 40, "forged".getBytes(StandardCharsets.UTF_8));
        sendRaw(spy, forged, twoAddress);

        MessengerStats stats = two.awaitStats(s -> s.received() == 3);
        assertThat(stats.rejected(RejectReason.REPLAYED)).isEqualTo(1);
        assertThat(stats.rejected(RejectReason.BAD_TAG)).isEqualTo(1);
        assertThat(stats.accepted()).isEqualTo(1);
        assertThat(two.inbox).isEmpty();
    }

    @Test
    void aFullReceiveQueueDropsAndCountsWhileTheClockIsBusy() throws Exception {
        WallClock clock = closing(new WallClock("udp-busy-robot", e -> { }));
        UdpTransport transport = closing(UdpTransport.open(unicastOnLoopback(1).withQueueCapacities(4, 4), clock));
        BlockingQueue<byte[]> delivered = new LinkedBlockingQueue<>();
        transport.setReceiver(delivered::add);
        CountDownLatch release = new CountDownLatch(1);
        clock.execute(() -> {
            try {
                release.await(WAIT_MS, TimeUnit.MILLISECONDS);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        });
        DatagramSocket peer = plainSocket();

        for (int i = 0; i < 50; i++) {
            sendRaw(peer, new byte[] {(byte) i}, transport.localAddress());
        }
        awaitTrue(() -> transport.stats().dropped() >= 46);
        release.countDown();
        awaitTrue(() -> transport.stats().received() == 4);

        assertThat(transport.stats()).isEqualTo(new TransportStats(0, 4, 46));
        List<Integer> firsts = new ArrayList<>();
        delivered.forEach(d -> firsts.add((int) d[0]));
        assertThat(firsts).containsExactly(0, 1, 2, 3);
    }

    @Test
    void oversizedDatagramsAndUnknownPeersAreDroppedAndCounted() throws Exception {
        WallClock clock = closing(new WallClock("udp-size-robot", e -> { }));
        UdpTransport transport = closing(UdpTransport.open(unicastOnLoopback(1).withMaxDatagramBytes(100), clock));
        BlockingQueue<byte[]> delivered = new LinkedBlockingQueue<>();
        transport.setReceiver(delivered::add);
        DatagramSocket peer = plainSocket();
        transport.setParticipants(Map.of(1, transport.localAddress(), 2, (InetSocketAddress) peer.getLocalSocketAddress()));

        transport.send(42, new byte[10]);
        transport.send(2, new byte[101]);
        transport.send(2, new byte[100]);
        assertThat(receiveOne(peer)).hasSize(100);
        sendRaw(peer, new byte[101], transport.localAddress());
        sendRaw(peer, new byte[] {7}, transport.localAddress());

        assertThat(delivered.poll(WAIT_MS, TimeUnit.MILLISECONDS)).containsExactly(7);
        // The sender thread counts a datagram after the socket took it: the peer may have it first.
        awaitTrue(() -> transport.stats().sent() == 1);
        assertThat(transport.stats()).isEqualTo(new TransportStats(1, 1, 3));
    }

    @Test
    void aUnicastBroadcastGoesToEveryOtherParticipantOnly() throws Exception {
        WallClock clock = closing(new WallClock("udp-broadcast-robot", e -> { }));
        UdpTransport transport = closing(UdpTransport.open(unicastOnLoopback(2), clock));
        BlockingQueue<byte[]> toSelf = new LinkedBlockingQueue<>();
        transport.setReceiver(toSelf::add);
        DatagramSocket a = plainSocket();
        DatagramSocket b = plainSocket();
        transport.setParticipants(Map.of(1, (InetSocketAddress) a.getLocalSocketAddress(), 2, transport.localAddress(),
                3, (InetSocketAddress) b.getLocalSocketAddress()));

        transport.broadcast(new byte[] {1, 2});

        assertThat(receiveOne(a)).containsExactly(1, 2);
        assertThat(receiveOne(b)).containsExactly(1, 2);
        awaitTrue(() -> transport.stats().sent() == 2);
        assertThat(toSelf).isEmpty();
        assertThat(transport.participants()).containsOnlyKeys(1, 2, 3);
    }

    @Test
    void closeStopsBothThreadsPromptlyAndLaterSendsAreDropped() throws Exception {
        WallClock clock = closing(new WallClock("udp-closing-robot", e -> { }));
        UdpTransport transport = UdpTransport.open(unicastOnLoopback(77), clock);
        transport.setParticipants(Map.of(1, new InetSocketAddress(LOOPBACK, 9)));
        assertThat(udpThreadsOf(77)).hasSize(2);

        long startMicros = timer.nowMicros();
        transport.close();
        long closeMicros = timer.nowMicros() - startMicros;
        transport.close();
        transport.send(1, new byte[1]);

        // Promptly: well within the two threads' 2 s joins, with room for a loaded machine's scheduling.
        assertThat(closeMicros).as("close() duration in microseconds").isLessThan(3_000_000);
        assertThat(udpThreadsOf(77)).isEmpty();
        assertThat(transport.stats().dropped()).isEqualTo(1);
    }

    private static List<Thread> udpThreadsOf(int id) {
        List<Thread> found = new ArrayList<>();
        for (Thread thread : Thread.getAllStackTraces().keySet()) {
            if (thread.isAlive() && (thread.getName().equals("starl-udp-receive-" + id)
                    || thread.getName().equals("starl-udp-send-" + id))) {
                assertThat(thread.isDaemon()).isTrue();
                found.add(thread);
            }
        }
        return found;
    }

    @Test
    void configurationsAreChecked() {
        InetSocketAddress any = new InetSocketAddress(LOOPBACK, 0);
        assertThatThrownBy(() -> UdpConfig.unicast(70_000, any, Map.of())).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> UdpConfig.multicast(1, any, new InetSocketAddress(LOOPBACK, 5000)))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("multicast");
        assertThatThrownBy(() -> UdpConfig.unicast(1, new InetSocketAddress("239.1.2.3", 0), Map.of()))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("wildcard");
        assertThatThrownBy(() -> unicastOnLoopback(1).withMaxDatagramBytes(0)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> unicastOnLoopback(1).withQueueCapacities(0, 1)).isInstanceOf(IllegalArgumentException.class);
        Map<Integer, InetSocketAddress> unordered = new HashMap<>();
        for (int id = 20; id > 0; id--) {
            unordered.put(id * 7919 % 101, any);
        }
        UdpConfig config = UdpConfig.unicast(1, any, unordered);
        assertThat(new ArrayList<>(config.participants().keySet())).isSorted();
        assertThat(config.isMulticast()).isFalse();
        assertThat(config.maxDatagramBytes()).isEqualTo(FrameCodec.MAX_DATAGRAM_BYTES);
    }

    @Test
    void twoRobotsTalkThroughAMulticastGroupOnLoopback() throws Exception {
        NetworkInterface loopback = NetworkInterface.getByInetAddress(LOOPBACK);
        InetAddress groupAddress = InetAddress.getByName("239.255.83.76");
        // Holds the port for the robots (multicast sockets reuse the address) and checks that
        // this host routes multicast over loopback at all; the test is skipped where it does not.
        MulticastSocket probe = closing(new MulticastSocket(new InetSocketAddress(0)));
        InetSocketAddress group = new InetSocketAddress(groupAddress, probe.getLocalPort());
        Assumptions.assumeTrue(loopbackMulticastWorks(probe, group, loopback), "no multicast over loopback here");
        InetSocketAddress bind = new InetSocketAddress(group.getPort());

        Robot one = new Robot(1, UdpConfig.multicast(1, bind, group).withMulticastInterface(loopback), KEY);
        Robot two = new Robot(2, UdpConfig.multicast(2, bind, group).withMulticastInterface(loopback), KEY);

        one.broadcast("to the group");

        assertThat(two.next()).isEqualTo(new Received(1, "to the group", "udp-robot-2"));
        // The send thread counts a datagram after socket.send returns, and loopback can hand the
        // group's copy back to robot 1 before that, so wait for the count rather than read it.
        MessengerStats ones = one.awaitStats(s -> s.rejected(RejectReason.FROM_SELF) == 1 && s.transport().sent() == 1);
        assertThat(ones.accepted()).as("its own datagram is not accepted").isZero();
        one.transport.send(2, new byte[1]);
        assertThat(one.transport.stats().dropped()).as("no unicast address for robot 2").isEqualTo(1);
    }

    private static boolean loopbackMulticastWorks(MulticastSocket probe, InetSocketAddress group, NetworkInterface loopback) {
        try {
            probe.setNetworkInterface(loopback);
            probe.joinGroup(group, loopback);
            probe.setSoTimeout(1_000);
            probe.send(new DatagramPacket(new byte[] {42}, 1, group));
            DatagramPacket packet = new DatagramPacket(new byte[8], 8);
            probe.receive(packet);
            return packet.getLength() == 1 && packet.getData()[0] == 42;
        } catch (SocketTimeoutException e) {
            return false;
        } catch (IOException e) {
            return false;
        }
    }
}
