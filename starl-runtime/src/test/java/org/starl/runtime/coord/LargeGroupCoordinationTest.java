package org.starl.runtime.coord;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import org.starl.runtime.codec.ByteWriter;
import org.starl.runtime.net.HandedInChannel;
import org.starl.runtime.net.MessageKind;
import org.starl.runtime.time.ManualClock;

/**
 * The failure detector, the election and the barriers of robot 5000 in a group of 10,000 of
 * which it hears three: what they keep is sized by those three, and they decide as if they had
 * looked at every id.
 */
class LargeGroupCoordinationTest {
    private static final int GROUP = 10_000;
    private static final int SELF = 5000;

    /** Robot {@code SELF}'s channel, into which the test hands its peers' messages. */
    private static final class Inbox {
        final HandedInChannel channel = new HandedInChannel(SELF);

        void heartbeat(int from) {
            channel.deliver(MessageKind.HEARTBEAT, from, new byte[] {1});
        }

        void reached(int from, long barrier) {
            channel.deliver(MessageKind.BARRIER_STATE, from, new ByteWriter(6).writeVarLong(barrier).toByteArray());
        }
    }

    private final ManualClock clock = new ManualClock();
    private final Inbox inbox = new Inbox();
    private final FailureDetector detector = new FailureDetector(inbox.channel, GROUP, clock, CoordConfig.DEFAULT);
    private final LeaderElection election = new LeaderElection(detector);
    private final Barriers barriers = new Barriers(inbox.channel, clock, CoordConfig.DEFAULT, detector);

    private void settleHearing(int... peers) {
        detector.start();
        long step = CoordConfig.DEFAULT.heartbeatPeriodMicros();
        for (long t = 0; t <= CoordConfig.DEFAULT.suspectTimeoutMicros(); t += step) {
            for (int peer : peers) {
                inbox.heartbeat(peer);
            }
            clock.advanceBy(step);
        }
        for (int peer : peers) {
            inbox.heartbeat(peer);
        }
    }

    @Test
    void theDetectorKeepsTheThreePeersItHearsAndTheLowestTrustedIdLeads() {
        settleHearing(9999, 4242, 6001);
        assertThat(detector.peersKnown()).isEqualTo(3);
        assertThat(detector.trusted()).containsExactly(4242, SELF, 6001, 9999);
        assertThat(election.leader()).isEqualTo(4242);
        assertThat(detector.trusts(4242)).isTrue();
        assertThat(detector.trusts(0)).isFalse();

        // 4242 falls silent: once suspected, this robot (the lowest id it still trusts) leads.
        for (long t = 0; t <= CoordConfig.DEFAULT.suspectTimeoutMicros(); t += CoordConfig.DEFAULT.heartbeatPeriodMicros()) {
            inbox.heartbeat(6001);
            inbox.heartbeat(9999);
            clock.advanceBy(CoordConfig.DEFAULT.heartbeatPeriodMicros());
        }
        inbox.heartbeat(6001);
        inbox.heartbeat(9999);
        assertThat(detector.trusted()).containsExactly(SELF, 6001, 9999);
        assertThat(election.leader()).isEqualTo(SELF);
        assertThat(detector.peersKnown()).isEqualTo(3);
    }

    @Test
    void aBarrierWaitsForTheTrustedPeersOnly() {
        settleHearing(7, 8000);
        assertThat(barriers.barrier(1)).isFalse();
        inbox.reached(7, 1);
        assertThat(barriers.barrier(1)).isFalse();
        assertThat(barriers.waitingAt()).isEqualTo(1);
        inbox.reached(8000, 2);
        assertThat(barriers.barrier(1)).isTrue();
        assertThat(barriers.reached(8000)).isEqualTo(2);
        assertThat(barriers.reached(9)).isZero();
    }
}
