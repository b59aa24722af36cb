package org.starl.cli;

import java.util.Arrays;
import org.starl.runtime.net.MessageChannel;
import org.starl.runtime.net.MessageKind;
import org.starl.runtime.time.Clock;

/**
 * A robot's message channel that notes when each peer was last heard: when a handler took an
 * authentic message from it. {@code starl run}'s status line says how many peers were heard
 * recently. Used on the robot's clock, like the channel it wraps.
 */
final class HeardPeers implements MessageChannel {
    private static final long NEVER = Long.MIN_VALUE;

    private final MessageChannel channel;
    private final Clock clock;
    private final long[] heardMicros;

    HeardPeers(MessageChannel channel, int participants, Clock clock) {
        this.channel = channel;
        this.clock = clock;
        this.heardMicros = new long[participants];
        Arrays.fill(heardMicros, NEVER);
    }

    @Override
    public int selfId() {
        return channel.selfId();
    }

    @Override
    public void broadcast(MessageKind kind, byte[] payload) {
        channel.broadcast(kind, payload);
    }

    @Override
    public void send(int peerId, MessageKind kind, byte[] payload) {
        channel.send(peerId, kind, payload);
    }

    @Override
    public void subscribe(MessageKind kind, MessageHandler handler) {
        channel.subscribe(kind, (sender, payload) -> {
            handler.onMessage(sender, payload);
            // Noted only once the handler took it: a payload it could not read says nothing of the peer.
            if (sender >= 0 && sender < heardMicros.length && sender != selfId()) {
                heardMicros[sender] = clock.nowMicros();
            }
        });
    }

    /** How many peers were heard within the last {@code micros}. */
    int heardWithin(long micros) {
        long now = clock.nowMicros();
        int heard = 0;
        for (long at : heardMicros) {
            if (at != NEVER && now - at <= micros) {
                heard++;
            }
        }
        return heard;
    }
}
