package org.starl.runtime.position;

import static org.assertj.core.api.Assertions.assertThat;

import java.net.DatagramPacket;
import java.net.DatagramSocket;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.time.ManualClock;
import org.starl.runtime.time.WallClock;

class PositionFeedTest {

    @Test
    void parsesTheDocumentedLine() {
        PositionFix fix = PositionFix.parse("create0 1200.5 -300 0\t90");
        assertThat(fix.name()).isEqualTo("create0");
        assertThat(fix.position()).isEqualTo(new ItemPosition(1200.5, -300, 0));
        assertThat(fix.yawRad()).isCloseTo(Math.PI / 2, org.assertj.core.data.Offset.offset(1e-12));
        assertThat(PositionFix.parse(fix.format()).name()).isEqualTo("create0");
    }

    @Test
    void rejectsMalformedLines() {
        assertThat(PositionFix.parse("create0 1 2 3")).isNull();
        assertThat(PositionFix.parse("create0 1 2 3 x")).isNull();
        assertThat(PositionFix.parse("create0 1 2 NaN 4")).isNull();
        assertThat(PositionFix.parse("create0 1 2 3 4 5")).isNull();
    }

    @Test
    void deliversOnlyItsOwnBodysFixesOnTheClock() throws Exception {
        BlockingQueue<PositionFix> fixes = new LinkedBlockingQueue<>();
        try (WallClock clock = new WallClock("feed-test", e -> { });
             PositionFeed feed = PositionFeed.open(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0), "b",
                     clock, fixes::add, e -> { });
             DatagramSocket server = new DatagramSocket()) {
            // The malformed line before the fix: the feed counts it before it hands the fix over, so the count is
            // there when the fix is (after it, the feed's thread could still be on its way to the line).
            byte[] data = "a 1 2 3 4\ngarbage\nb 10 20 0 0\n".getBytes(StandardCharsets.UTF_8);
            server.send(new DatagramPacket(data, data.length, feed.localAddress()));
            PositionFix fix = fixes.poll(5, TimeUnit.SECONDS);
            assertThat(fix).isNotNull();
            assertThat(fix.position()).isEqualTo(new ItemPosition(10, 20, 0));
            assertThat(fixes.poll(200, TimeUnit.MILLISECONDS)).isNull();
            assertThat(feed.malformed()).isEqualTo(1);
        }
    }

    @Test
    void watchdogStartsStaleGoesFreshAndStaleAgain() {
        ManualClock clock = new ManualClock();
        List<String> events = new ArrayList<>();
        PositionWatchdog watchdog = new PositionWatchdog(clock, 400_000, new PositionWatchdog.Listener() {
            @Override
            public void stale() {
                events.add("stale@" + clock.nowMicros());
            }

            @Override
            public void fresh() {
                events.add("fresh@" + clock.nowMicros());
            }
        });
        watchdog.start();
        clock.advanceTo(1_000_000);
        assertThat(watchdog.isStale()).isTrue();
        assertThat(events).isEmpty();
        watchdog.fixed();
        clock.advanceTo(1_300_000);
        watchdog.fixed();
        clock.advanceTo(1_600_000);
        assertThat(events).containsExactly("fresh@1000000");
        clock.advanceTo(2_000_000);
        assertThat(events).containsExactly("fresh@1000000", "stale@1800000");
        watchdog.fixed();
        assertThat(events).containsExactly("fresh@1000000", "stale@1800000", "fresh@2000000");
    }

    @Test
    void datagramsFromSendersNotBelievedAreDroppedUnreadAndCounted() throws Exception {
        BlockingQueue<PositionFix> fixes = new LinkedBlockingQueue<>();
        BlockingQueue<PositionFix> others = new LinkedBlockingQueue<>();
        SourceFilter server = SourceFilter.of(List.of(AddressRange.parse("127.0.0.1/32")));
        try (WallClock clock = new WallClock("feed-test", e -> { });
             PositionFeed feed = PositionFeed.open(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0), "b",
                     server, clock, fixes::add, others::add, e -> { });
             DatagramSocket spoofer = new DatagramSocket(new InetSocketAddress(InetAddress.getByName("127.0.0.2"), 0));
             DatagramSocket trusted = new DatagramSocket(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0))) {
            byte[] spoof = "b 9000 9000 0 0\na 1 1 0 0\ngarbage\n".getBytes(StandardCharsets.UTF_8);
            spoofer.send(new DatagramPacket(spoof, spoof.length, feed.localAddress()));
            spoofer.send(new DatagramPacket(spoof, spoof.length, feed.localAddress()));
            byte[] real = "b 10 20 0 0\n".getBytes(StandardCharsets.UTF_8);
            trusted.send(new DatagramPacket(real, real.length, feed.localAddress()));
            PositionFix fix = fixes.poll(5, TimeUnit.SECONDS);
            assertThat(fix).isNotNull();
            assertThat(fix.position()).isEqualTo(new ItemPosition(10, 20, 0));
            assertThat(feed.foreign()).isEqualTo(2);
            assertThat(feed.malformed()).as("a foreign datagram is not even parsed").isZero();
            assertThat(feed.received()).isEqualTo(1);
            assertThat(others).isEmpty();
        }
    }

    @Test
    void threeImplausibleFixesWithinTheTimeoutDistrustTheFeedUntilTheyStop() {
        ManualClock clock = new ManualClock();
        List<String> events = new ArrayList<>();
        PositionWatchdog watchdog = new PositionWatchdog(clock, 400_000, new PositionWatchdog.Listener() {
            @Override
            public void stale() {
                events.add("stale@" + clock.nowMicros());
            }

            @Override
            public void distrusted() {
                events.add("distrusted@" + clock.nowMicros());
            }

            @Override
            public void fresh() {
                events.add("fresh@" + clock.nowMicros());
            }
        });
        watchdog.start();
        watchdog.fixed();
        // Implausible fixes interleaved with plausible ones, 150 ms apart: two within 400 ms are tolerated.
        for (long t = 50_000; t <= 1_000_000; t += 50_000) {
            clock.advanceTo(t);
            if (t == 100_000 || t == 450_000 || t == 800_000) {
                watchdog.implausible();
            } else {
                watchdog.fixed();
            }
        }
        assertThat(events).containsExactly("fresh@0");
        // Three within 400 ms: held, though plausible fixes keep coming.
        clock.advanceTo(1_300_000);
        watchdog.implausible();
        clock.advanceTo(1_400_000);
        watchdog.implausible();
        watchdog.fixed();
        clock.advanceTo(1_500_000);
        watchdog.implausible();
        assertThat(events).containsExactly("fresh@0", "distrusted@1500000");
        assertThat(watchdog.isStale()).isTrue();
        clock.advanceTo(1_600_000);
        watchdog.fixed();
        clock.advanceTo(1_700_000);
        watchdog.fixed();
        assertThat(events).as("the implausible fixes of 1.3 s to 1.5 s are within 400 ms").hasSize(2);
        clock.advanceTo(1_750_000);
        watchdog.fixed();
        assertThat(events).containsExactly("fresh@0", "distrusted@1500000", "fresh@1750000");
        assertThat(watchdog.isStale()).isFalse();
    }
}
