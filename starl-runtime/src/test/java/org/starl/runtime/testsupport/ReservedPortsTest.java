package org.starl.runtime.testsupport;

import static org.assertj.core.api.Assertions.assertThat;

import java.net.DatagramSocket;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.ServerSocket;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.HashSet;
import java.util.Set;
import org.junit.jupiter.api.Test;

class ReservedPortsTest {

    @Test
    void portsAreDistinctFreeAndOutsideTheRangeThatPortZeroDrawsFrom() throws Exception {
        int[] first = ReservedPorts.reserve(4);
        int[] second = ReservedPorts.reserve(3);
        Set<Integer> all = new HashSet<>();
        Arrays.stream(first).forEach(all::add);
        Arrays.stream(second).forEach(all::add);
        assertThat(all).as("no port is handed out twice").hasSize(7);
        int ephemeralStart = ReservedPorts.ephemeralStart();
        assertThat(ephemeralStart).isGreaterThan(21_000);
        for (int port : all) {
            assertThat(port).isBetween(20_000, ephemeralStart - 1);
            InetSocketAddress address = new InetSocketAddress(InetAddress.getLoopbackAddress(), port);
            try (DatagramSocket udp = new DatagramSocket(address); ServerSocket tcp = new ServerSocket()) {
                tcp.bind(address);
                assertThat(udp.getLocalPort()).isEqualTo(port);
            }
        }
    }

    @Test
    void aPortTakenByAnotherJvmIsSkipped() throws Exception {
        int[] mine = ReservedPorts.reserve(2);
        // Another JVM reserves while this one holds its ports: it gets others.
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        Process other = new ProcessBuilder(java, "-cp", System.getProperty("java.class.path"),
                PrintReserved.class.getName(), "50").redirectErrorStream(true).start();
        String out = new String(other.getInputStream().readAllBytes()).trim();
        assertThat(other.waitFor()).as(out).isZero();
        Set<Integer> theirs = new HashSet<>();
        for (String port : out.split(" ")) {
            theirs.add(Integer.parseInt(port));
        }
        assertThat(theirs).hasSize(50).doesNotContain(mine[0], mine[1]);
    }

    /** Reserves args[0] ports and prints them, for the test above. */
    public static final class PrintReserved {
        public static void main(String[] args) {
            int[] ports = ReservedPorts.reserve(Integer.parseInt(args[0]));
            StringBuilder out = new StringBuilder();
            for (int port : ports) {
                out.append(out.length() == 0 ? "" : " ").append(port);
            }
            System.out.println(out);
        }
    }
}
