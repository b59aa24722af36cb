package org.starl.runtime.coord;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.starl.runtime.codec.MalformedPayloadException;
import org.starl.runtime.dsm.WriteSet;
import org.starl.runtime.random.RandomSource;

class CoordMessagesTest {

    @Test
    void messagesRoundTrip() {
        LockMessages.Grant grant = new LockMessages.Grant("inc", 42L << 40 | 7, -5, WriteSet.of(List.of(new byte[] {1, 2, 3})));
        LockMessages.Grant read = LockMessages.readGrant(LockMessages.grant(grant));
        assertThat(read.lock()).isEqualTo("inc");
        assertThat(read.token()).isEqualTo(grant.token());
        assertThat(read.echoMicros()).isEqualTo(-5);
        assertThat(read.writes().payloads()).hasSize(1);
        assertThat(read.writes().payloads().get(0)).containsExactly(1, 2, 3);
        assertThat(LockMessages.readRequest(LockMessages.request(new LockMessages.Request("a", 9))))
                .isEqualTo(new LockMessages.Request("a", 9));
        assertThat(LockMessages.readRelease(LockMessages.release(new LockMessages.Release("a", 3, WriteSet.NONE)))
                .token()).isEqualTo(3);
    }

    @Test
    void truncatedOrRandomPayloadsFailOnlyAsMalformed() {
        byte[] valid = LockMessages.grant(new LockMessages.Grant("lock", 5, 100, WriteSet.of(List.of(new byte[] {9, 9}))));
        for (int length = 0; length < valid.length; length++) {
            byte[] cut = java.util.Arrays.copyOf(valid, length);
            assertThatThrownBy(() -> LockMessages.readGrant(cut)).isInstanceOf(MalformedPayloadException.class);
        }
        RandomSource random = RandomSource.seeded(3);
        for (int i = 0; i < 5000; i++) {
            byte[] junk = new byte[random.nextInt(40)];
            for (int b = 0; b < junk.length; b++) {
                junk[b] = (byte) random.nextInt(256);
            }
            for (Runnable decode : List.<Runnable>of(() -> LockMessages.readGrant(junk),
                    () -> LockMessages.readRequest(junk), () -> LockMessages.readRelease(junk))) {
                try {
                    decode.run();
                } catch (MalformedPayloadException expected) {
                    // the only failure allowed
                }
            }
        }
    }

    @Test
    void junkSentToTheServicesIsCountedAndIgnored() {
        Group group = new Group(2, 1, org.starl.runtime.net.NetworkConditions.IDEAL, CoordConfig.DEFAULT);
        group.start();
        group.clock.advanceBy(2_000_000);
        for (org.starl.runtime.net.MessageKind kind : List.of(org.starl.runtime.net.MessageKind.HEARTBEAT,
                org.starl.runtime.net.MessageKind.BARRIER_STATE, org.starl.runtime.net.MessageKind.LOCK_REQUEST,
                org.starl.runtime.net.MessageKind.LOCK_GRANT, org.starl.runtime.net.MessageKind.LOCK_RELEASE)) {
            group.messengers.get(1).send(0, kind, new byte[] {(byte) 0xFF, (byte) 0xFF});
        }
        group.clock.advanceBy(100_000);
        assertThat(group.messengers.get(0).stats().rejected()
                .get(org.starl.runtime.net.RejectReason.MALFORMED_PAYLOAD)).isEqualTo(5);
        assertThat(group.agreedLeader()).isZero();
    }
}
