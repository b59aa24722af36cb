package org.starl.runtime.net;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;
import org.starl.runtime.time.ManualClock;

class PeersHeardTest {
    @Test
    void aPeerCountsAsHeardForAWhileAfterAHandlerTookItsMessage() {
        ManualClock clock = new ManualClock();
        HandedInChannel channel = new HandedInChannel(0);
        PeersHeard peers = new PeersHeard(channel, 4, clock);
        peers.subscribe(MessageKind.HEARTBEAT, (sender, payload) -> { });
        peers.subscribe(MessageKind.DSM_DIGEST, (sender, payload) -> {
            throw new IllegalArgumentException("unreadable");
        });
        assertThat(peers.heardWithin(2_000_000)).isZero();
        channel.deliver(MessageKind.HEARTBEAT, 1, new byte[0]);
        channel.deliver(MessageKind.HEARTBEAT, 0, new byte[0]);
        channel.deliver(MessageKind.HEARTBEAT, 99, new byte[0]);
        assertThatThrownBy(() -> channel.deliver(MessageKind.DSM_DIGEST, 2, new byte[0]))
                .hasMessage("unreadable");
        assertThat(peers.heardWithin(2_000_000)).as("only peer 1: not itself, not an id outside the group, "
                + "not a message its handler refused").isEqualTo(1);
        clock.advanceBy(1_500_000);
        channel.deliver(MessageKind.HEARTBEAT, 3, new byte[0]);
        assertThat(peers.heardWithin(2_000_000)).isEqualTo(2);
        clock.advanceBy(1_000_000);
        assertThat(peers.heardWithin(2_000_000)).isEqualTo(1);
    }

    @Test
    void inAGroupOfTenThousandOnlyThePeersHeardAreKept() {
        ManualClock clock = new ManualClock();
        HandedInChannel channel = new HandedInChannel(0);
        PeersHeard peers = new PeersHeard(channel, 10_000, clock);
        peers.subscribe(MessageKind.HEARTBEAT, (sender, payload) -> { });
        for (int sender : new int[] {9999, 17, 4242, 17}) {
            channel.deliver(MessageKind.HEARTBEAT, sender, new byte[0]);
        }
        assertThat(peers.peersKnown()).isEqualTo(3);
        assertThat(peers.heardWithin(1)).isEqualTo(3);
    }
}
