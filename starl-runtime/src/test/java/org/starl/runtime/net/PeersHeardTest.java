package org.starl.runtime.net;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.EnumMap;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.starl.runtime.time.ManualClock;

class PeersHeardTest {
    /** A channel that hands messages to its handlers when the test says. */
    private static final class Loopback implements MessageChannel {
        final Map<MessageKind, MessageHandler> handlers = new EnumMap<>(MessageKind.class);

        @Override
        public int selfId() {
            return 0;
        }

        @Override
        public void broadcast(MessageKind kind, byte[] payload) {
        }

        @Override
        public void send(int peerId, MessageKind kind, byte[] payload) {
        }

        @Override
        public void subscribe(MessageKind kind, MessageHandler handler) {
            handlers.put(kind, handler);
        }
    }

    @Test
    void aPeerCountsAsHeardForAWhileAfterAHandlerTookItsMessage() {
        ManualClock clock = new ManualClock();
        Loopback channel = new Loopback();
        PeersHeard peers = new PeersHeard(channel, 4, clock);
        peers.subscribe(MessageKind.HEARTBEAT, (sender, payload) -> { });
        peers.subscribe(MessageKind.DSM_DIGEST, (sender, payload) -> {
            throw new IllegalArgumentException("unreadable");
        });
        assertThat(peers.heardWithin(2_000_000)).isZero();
        channel.handlers.get(MessageKind.HEARTBEAT).onMessage(1, new byte[0]);
        channel.handlers.get(MessageKind.HEARTBEAT).onMessage(0, new byte[0]);
        channel.handlers.get(MessageKind.HEARTBEAT).onMessage(99, new byte[0]);
        assertThatThrownBy(() -> channel.handlers.get(MessageKind.DSM_DIGEST).onMessage(2, new byte[0]))
                .hasMessage("unreadable");
        assertThat(peers.heardWithin(2_000_000)).as("only peer 1: not itself, not an id outside the group, "
                + "not a message its handler refused").isEqualTo(1);
        clock.advanceBy(1_500_000);
        channel.handlers.get(MessageKind.HEARTBEAT).onMessage(3, new byte[0]);
        assertThat(peers.heardWithin(2_000_000)).isEqualTo(2);
        clock.advanceBy(1_000_000);
        assertThat(peers.heardWithin(2_000_000)).isEqualTo(1);
    }

    @Test
    void inAGroupOfTenThousandOnlyThePeersHeardAreKept() {
        ManualClock clock = new ManualClock();
        Loopback channel = new Loopback();
        PeersHeard peers = new PeersHeard(channel, 10_000, clock);
        peers.subscribe(MessageKind.HEARTBEAT, (sender, payload) -> { });
        for (int sender : new int[] {9999, 17, 4242, 17}) {
            channel.handlers.get(MessageKind.HEARTBEAT).onMessage(sender, new byte[0]);
        }
        assertThat(peers.peersKnown()).isEqualTo(3);
        assertThat(peers.heardWithin(1)).isEqualTo(3);
    }
}
