package org.starl.platforms.fakes;

import static org.assertj.core.api.Assertions.assertThat;

import java.net.DatagramPacket;
import java.net.DatagramSocket;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.nio.charset.StandardCharsets;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.position.PositionFix;
import org.starl.runtime.time.ManualClock;

/** The fake's own localisation server: its true pose, as a feed line, to every robot's feed port, 20 times a second. */
class FeedSenderTest {

    @Test
    void sendsThePoseAsAFeedLineToEveryTarget() throws Exception {
        ManualClock clock = new ManualClock();
        InetAddress loopback = InetAddress.getLoopbackAddress();
        try (DatagramSocket own = new DatagramSocket(0, loopback);
             DatagramSocket other = new DatagramSocket(0, loopback)) {
            own.setSoTimeout(5_000);
            other.setSoTimeout(5_000);
            Pose[] pose = {Pose.of(1200.5, 830, 0, Math.toRadians(90))};
            try (FeedSender feed = new FeedSender(List.of(new InetSocketAddress(loopback, own.getLocalPort()),
                    new InetSocketAddress(loopback, other.getLocalPort())), "create0", () -> pose[0])) {
                feed.start(clock);
                clock.advanceBy(0);
                assertThat(receive(own)).isEqualTo(new PositionFix("create0", pose[0].position(), pose[0].yawRad()));
                assertThat(receive(other).name()).isEqualTo("create0");
                pose[0] = Pose.of(1300, 830, 0, 0);
                clock.advanceBy(FeedSender.PERIOD_MICROS);
                assertThat(receive(own).position().x()).isEqualTo(1300);
                assertThat(receive(other).position().x()).isEqualTo(1300);
                assertThat(feed.sent()).isEqualTo(4);
                assertThat(feed.lastError()).isNull();
            }
        }
    }

    private static PositionFix receive(DatagramSocket socket) throws Exception {
        byte[] buffer = new byte[512];
        DatagramPacket packet = new DatagramPacket(buffer, buffer.length);
        socket.receive(packet);
        String line = new String(buffer, 0, packet.getLength(), StandardCharsets.UTF_8).strip();
        return PositionFix.parse(line);
    }
}
