package org.starl.platforms.android;

import java.util.concurrent.atomic.AtomicLongArray;
import org.starl.runtime.net.MessageChannel;
import org.starl.runtime.net.MessageKind;
import org.starl.runtime.time.Clock;

/**
 * The robot's message channel, noting when each peer was last heard from (any accepted
 * message: shared-memory digests go out every 200 ms, so a live peer is heard often), for the
 * phone to show. Readable from any thread.
 */
public final class PeersHeard implements MessageChannel {
    private final MessageChannel channel;
    private final Clock clock;
    private final AtomicLongArray lastHeardMicros;

    /** Wraps {@code channel} of a group of {@code participants}. */
    public PeersHeard(MessageChannel channel, int participants, Clock clock) {
        this.channel = channel;
        this.clock = clock;
        this.lastHeardMicros = new AtomicLongArray(participants);
        for (int i = 0; i < participants; i++) {
            lastHeardMicros.set(i, Long.MIN_VALUE);
        }
    }

    /** How many other participants were heard from within the last {@code windowMicros}. */
    public int heardWithin(long windowMicros) {
        long now = clock.nowMicros();
        int heard = 0;
        for (int id = 0; id < lastHeardMicros.length(); id++) {
            long last = lastHeardMicros.get(id);
            if (id != channel.selfId() && last != Long.MIN_VALUE && now - last <= windowMicros) {
                heard++;
            }
        }
        return heard;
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
            if (sender >= 0 && sender < lastHeardMicros.length()) {
                lastHeardMicros.set(sender, clock.nowMicros());
            }
            handler.onMessage(sender, payload);
        });
    }
}
