package org.starl.runtime.testsupport;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.net.DatagramSocket;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.ServerSocket;
import java.nio.channels.FileChannel;
import java.nio.channels.FileLock;
import java.nio.channels.OverlappingFileLockException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.ArrayList;
import java.util.List;
import java.util.TreeMap;

/**
 * Loopback ports for tests whose processes must know one another's ports before any of them
 * binds (the participants of a {@code starl run} config, a position feed). Binding port 0,
 * closing it and handing the number on is a race: the kernel gives the port to the next
 * socket bound to port 0, in this JVM or any other. So the ports come from below the kernel's
 * ephemeral range, where port 0 never lands, and each is held by an exclusive lock on a file
 * of its own in the temporary directory until this JVM exits: every test JVM on the machine
 * that reserves ports here skips the ones another holds. A port is handed out only if a UDP
 * and a TCP socket can bind it on the loopback address at that moment (nothing else uses it).
 */
public final class ReservedPorts {
    /** The lowest port handed out: clear of the well-known and most registered services. */
    private static final int LOWEST_PORT = 20_000;
    /** Where Linux's ephemeral range starts unless /proc says otherwise (macOS and Windows start higher). */
    private static final int DEFAULT_EPHEMERAL_START = 32_768;
    private static final Path LOCKS = Path.of(System.getProperty("java.io.tmpdir"), "starl-test-ports");
    /** The locks this JVM holds, by port: kept open (and so held) until the JVM exits. */
    private static final TreeMap<Integer, FileChannel> HELD = new TreeMap<>();
    private static int next = -1;

    private ReservedPorts() {
    }

    /** {@code count} distinct ports on 127.0.0.1, each free now and reserved for this JVM until it exits. */
    public static synchronized int[] reserve(int count) {
        int first = LOWEST_PORT;
        int end = ephemeralStart();
        if (next < 0) {
            // Start at a place of this JVM's own, so that JVMs started together rarely try the same ports.
            next = first + (int) (ProcessHandle.current().pid() * 97 % (end - first));
        }
        List<Integer> ports = new ArrayList<>();
        for (int tried = 0; tried < end - first && ports.size() < count; tried++) {
            int port = next;
            next = next + 1 < end ? next + 1 : first;
            if (!HELD.containsKey(port) && lock(port) && bindable(port)) {
                ports.add(port);
            }
        }
        if (ports.size() < count) {
            throw new IllegalStateException("only " + ports.size() + " of " + count + " ports free between " + first
                    + " and " + end + " (locks in " + LOCKS + ")");
        }
        int[] result = new int[count];
        for (int i = 0; i < count; i++) {
            result[i] = ports.get(i);
        }
        return result;
    }

    /** Takes the port's lock file for good, or says another JVM holds it. */
    private static boolean lock(int port) {
        try {
            Files.createDirectories(LOCKS);
            FileChannel channel = FileChannel.open(LOCKS.resolve(port + ".lock"), StandardOpenOption.CREATE,
                    StandardOpenOption.WRITE);
            FileLock lock;
            try {
                lock = channel.tryLock();
            } catch (OverlappingFileLockException e) {
                lock = null;
            }
            if (lock == null) {
                channel.close();
                return false;
            }
            HELD.put(port, channel);
            return true;
        } catch (IOException e) {
            throw new UncheckedIOException("cannot lock a port in " + LOCKS, e);
        }
    }

    /** Whether nothing is bound to the port now, for UDP or TCP. */
    private static boolean bindable(int port) {
        InetSocketAddress address = new InetSocketAddress(InetAddress.getLoopbackAddress(), port);
        try (DatagramSocket udp = new DatagramSocket(address); ServerSocket tcp = new ServerSocket()) {
            tcp.setReuseAddress(true);
            tcp.bind(address);
            return true;
        } catch (IOException e) {
            return false;
        }
    }

    /** The first port of the kernel's ephemeral range; ports are handed out below it. */
    static int ephemeralStart() {
        Path range = Path.of("/proc/sys/net/ipv4/ip_local_port_range");
        // Read line by line: Files.readString trusts the size /proc reports and reads too little.
        try (BufferedReader reader = Files.newBufferedReader(range)) {
            String line = reader.readLine();
            int start = line == null ? 0 : Integer.parseInt(line.trim().split("\\s+")[0]);
            if (start > LOWEST_PORT + 1_000) {
                return start;
            }
        } catch (IOException | NumberFormatException e) {
            // The usual range then.
        }
        return DEFAULT_EPHEMERAL_START;
    }
}
