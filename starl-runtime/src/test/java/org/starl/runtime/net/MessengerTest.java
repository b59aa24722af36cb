package org.starl.runtime.net;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.ManualClock;

class MessengerTest {
    private static final int GROUP = 3;
    private static final GroupKey KEY = GroupKey.fromPassphrase("messenger test group");

    private final ManualClock clock = new ManualClock();
    private final SimulatedRadio network = new SimulatedRadio(clock, RandomSource.seeded(11));

    /** One message as a handler saw it. */
    private record Received(int senderId, String text) {
    }

    private Messenger robot(int id) {
        return robot(id, KEY, 0);
    }

    private Messenger robot(int id, GroupKey key, long bootEpoch) {
        return new Messenger(network.endpoint(id), new FrameCodec(GROUP, key, id), bootEpoch);
    }

    private static List<Received> inbox(Messenger messenger, MessageKind kind) {
        List<Received> inbox = new ArrayList<>();
        messenger.subscribe(kind, (sender, payload) -> inbox.add(new Received(sender, text(payload))));
        return inbox;
    }

    private static byte[] bytes(String text) {
        return text.getBytes(StandardCharsets.UTF_8);
    }

    private static String text(byte[] payload) {
        return new String(payload, StandardCharsets.UTF_8);
    }

    /** A raw endpoint that keeps every datagram it receives, to replay them. */
    private List<byte[]> tap(Transport endpoint) {
        List<byte[]> captured = new ArrayList<>();
        endpoint.setReceiver(captured::add);
        return captured;
    }

    @Test
    void broadcastsAndSendsReachTheHandlersOfTheirKind() {
        Messenger one = robot(1);
        Messenger two = robot(2);
        Messenger three = robot(3);
        List<Received> updatesAtTwo = inbox(two, MessageKind.DSM_UPDATE);
        List<Received> updatesAtThree = inbox(three, MessageKind.DSM_UPDATE);
        List<Received> digestsAtThree = inbox(three, MessageKind.DSM_DIGEST);

        one.broadcast(MessageKind.DSM_UPDATE, bytes("x=1"));
        one.send(3, MessageKind.DSM_DIGEST, bytes("have x@1"));
        two.send(3, MessageKind.DSM_UPDATE, bytes("y=2"));
        clock.advanceBy(1);

        assertThat(updatesAtTwo).containsExactly(new Received(1, "x=1"));
        assertThat(updatesAtThree).containsExactly(new Received(1, "x=1"), new Received(2, "y=2"));
        assertThat(digestsAtThree).containsExactly(new Received(1, "have x@1"));
        assertThat(one.stats().sent()).isEqualTo(2);
        assertThat(one.stats().transport().sent()).as("a broadcast to two peers is two datagrams").isEqualTo(3);
        assertThat(three.stats().accepted()).isEqualTo(3);
        assertThat(three.selfId()).isEqualTo(3);
    }

    @Test
    void aRobotWithTheWrongKeyIsRejectedAsBadTag() {
        Messenger two = robot(2);
        List<Received> inbox = inbox(two, MessageKind.DSM_UPDATE);
        Messenger outsider = robot(4, GroupKey.fromPassphrase("another group's passphrase"), 0);

        outsider.broadcast(MessageKind.DSM_UPDATE, bytes("x=666"));
        clock.advanceBy(1);

        assertThat(inbox).isEmpty();
        assertThat(two.stats().rejected(RejectReason.BAD_TAG)).isEqualTo(1);
        assertThat(two.stats().accepted()).isZero();
    }

    @Test
    void aRobotOfAnotherGroupIsRejectedAsWrongGroup() {
        Messenger two = robot(2);
        Messenger neighbour = new Messenger(network.endpoint(5), new FrameCodec(GROUP + 1, KEY, 5), 0);

        neighbour.broadcast(MessageKind.DSM_UPDATE, bytes("x=1"));
        clock.advanceBy(1);

        assertThat(two.stats().rejected(RejectReason.WRONG_GROUP)).isEqualTo(1);
    }

    @Test
    void aReplayedDatagramIsRejectedAndCounted() {
        Messenger one = robot(1);
        Messenger two = robot(2);
        List<Received> inbox = inbox(two, MessageKind.DSM_UPDATE);
        Transport attacker = network.endpoint(9);
        List<byte[]> captured = tap(attacker);

        one.broadcast(MessageKind.DSM_UPDATE, bytes("x=1"));
        clock.advanceBy(1);
        attacker.send(2, captured.get(0));
        attacker.send(2, captured.get(0));
        one.broadcast(MessageKind.DSM_UPDATE, bytes("x=2"));
        clock.advanceBy(1);

        assertThat(inbox).containsExactly(new Received(1, "x=1"), new Received(1, "x=2"));
        assertThat(two.stats().rejected(RejectReason.REPLAYED)).isEqualTo(2);
    }

    @Test
    void aRobotsOwnFrameLoopedBackIsRejectedAsFromSelf() {
        Messenger two = robot(2);
        Transport mirror = network.endpoint(9);
        List<byte[]> captured = tap(mirror);

        two.broadcast(MessageKind.DSM_UPDATE, bytes("x=1"));
        clock.advanceBy(1);
        mirror.send(2, captured.get(0));
        clock.advanceBy(1);

        assertThat(two.stats().rejected(RejectReason.FROM_SELF)).isEqualTo(1);
    }

    @Test
    void aHandlerThatThrowsCostsOneMessageAndTheRobotKeepsReceiving() {
        Messenger one = robot(1);
        Messenger two = robot(2);
        List<String> parsed = new ArrayList<>();
        two.subscribe(MessageKind.DSM_UPDATE, (sender, payload) -> parsed.add(String.valueOf(Integer.parseInt(text(payload)))));

        one.broadcast(MessageKind.DSM_UPDATE, bytes("12"));
        one.broadcast(MessageKind.DSM_UPDATE, bytes("not a number"));
        one.broadcast(MessageKind.DSM_UPDATE, bytes("34"));
        clock.advanceBy(1);

        assertThat(parsed).containsExactly("12", "34");
        assertThat(two.stats().rejected(RejectReason.MALFORMED_PAYLOAD)).isEqualTo(1);
        assertThat(two.stats().accepted()).isEqualTo(2);
    }

    @Test
    void authenticMessagesOfAKindNobodyHandlesAreCountedAsUnhandled() {
        Messenger one = robot(1);
        Messenger two = robot(2);
        List<Received> updates = inbox(two, MessageKind.DSM_UPDATE);

        one.broadcast(MessageKind.DSM_DIGEST, bytes("have x@1"));
        clock.advanceBy(1);

        assertThat(updates).isEmpty();
        assertThat(two.stats().unhandled()).isEqualTo(1);
    }

    @Test
    void subscribingAgainReplacesTheHandler() {
        Messenger one = robot(1);
        Messenger two = robot(2);
        List<Received> first = inbox(two, MessageKind.DSM_UPDATE);
        List<Received> second = inbox(two, MessageKind.DSM_UPDATE);

        one.broadcast(MessageKind.DSM_UPDATE, bytes("x=1"));
        clock.advanceBy(1);

        assertThat(first).isEmpty();
        assertThat(second).hasSize(1);
    }

    @Test
    void aRobotRestartedWithALaterBootEpochIsHeardAndOneWithTheSameEpochLooksReplayed() {
        Messenger two = robot(2);
        List<Received> inbox = inbox(two, MessageKind.DSM_UPDATE);

        run(1_700_000_000L, "run 1");
        run(1_700_000_000L, "run 2, same epoch");
        run(1_700_000_005L, "run 3, later epoch");

        assertThat(inbox).extracting(Received::text).containsExactly("run 1", "run 3, later epoch");
        assertThat(two.stats().rejected(RejectReason.REPLAYED)).isEqualTo(1);
    }

    /** Robot 1 boots at {@code bootEpoch}, broadcasts its first message, and stops. */
    private void run(long bootEpoch, String message) {
        Transport endpoint = network.endpoint(1);
        new Messenger(endpoint, new FrameCodec(GROUP, KEY, 1), bootEpoch).broadcast(MessageKind.DSM_UPDATE, bytes(message));
        clock.advanceBy(1);
        endpoint.close();
    }

    @Test
    void everyDatagramLandsInExactlyOneCounter() {
        Messenger one = robot(1);
        Messenger two = robot(2);
        two.subscribe(MessageKind.DSM_UPDATE, (sender, payload) -> {
            if (payload.length == 0) {
                throw new IllegalArgumentException("empty");
            }
        });
        Transport raw = network.endpoint(9);
        List<byte[]> captured = tap(raw);

        one.broadcast(MessageKind.DSM_UPDATE, bytes("a"));
        one.broadcast(MessageKind.DSM_UPDATE, new byte[0]);
        one.broadcast(MessageKind.DSM_DIGEST, bytes("d"));
        clock.advanceBy(1);
        raw.send(2, captured.get(0));
        raw.send(2, new byte[] {1, 2, 3});
        raw.send(2, new byte[100]);
        clock.advanceBy(1);

        MessengerStats stats = two.stats();
        assertThat(stats.accepted()).isEqualTo(1);
        assertThat(stats.unhandled()).isEqualTo(1);
        assertThat(stats.rejected()).containsOnlyKeys(RejectReason.values());
        assertThat(stats.rejected(RejectReason.MALFORMED_PAYLOAD)).isEqualTo(1);
        assertThat(stats.rejected(RejectReason.REPLAYED)).isEqualTo(1);
        assertThat(stats.rejected(RejectReason.TRUNCATED)).isEqualTo(1);
        assertThat(stats.rejected(RejectReason.BAD_MAGIC)).isEqualTo(1);
        assertThat(stats.rejectedTotal()).isEqualTo(4);
        assertThat(stats.received()).isEqualTo(6).isEqualTo(stats.transport().received());
        assertThat(new ArrayList<>(stats.rejected().keySet())).containsExactly(RejectReason.values());
        assertThatThrownBy(() -> stats.rejected().put(RejectReason.BAD_TAG, 5L))
                .isInstanceOf(UnsupportedOperationException.class);
    }

    @Test
    void anOversizedPayloadIsTheCallersErrorAndSendsNothing() {
        Messenger one = robot(1);
        robot(2);
        assertThatThrownBy(() -> one.broadcast(MessageKind.DSM_UPDATE, new byte[FrameCodec.MAX_PAYLOAD_BYTES + 1]))
                .isInstanceOf(IllegalArgumentException.class);
        assertThat(one.stats().sent()).isZero();
        assertThat(one.stats().transport()).isEqualTo(new TransportStats(0, 0, 0));
    }

    @Test
    void theTransportAndTheCodecMustBeTheSameRobot() {
        Transport endpoint = network.endpoint(1);
        assertThatThrownBy(() -> new Messenger(endpoint, new FrameCodec(GROUP, KEY, 2), 0))
                .isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> new Messenger(endpoint, new FrameCodec(GROUP, KEY, 1), -1))
                .isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> new Messenger(endpoint, new FrameCodec(GROUP, KEY, 1), 1L << 32))
                .isInstanceOf(IllegalArgumentException.class);
    }
}
