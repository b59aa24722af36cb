package org.starl.runtime.net;

import java.util.concurrent.atomic.AtomicLongArray;
import org.starl.runtime.time.Clock;

/**
 * A robot's message channel that notes when each peer was last heard: when a handler took an
 * authentic message from it (shared-memory digests go out every 200 ms, so a live peer is heard
 * often). A real robot's status — {@code starl run}'s status line, the phone's notification —
 * says how many peers were heard recently. Readable from any thread.
 */
public final class PeersHeard implements MessageChannel {
    private static final long NEVER = Long.MIN_VALUE;

    private final MessageChannel channel;
    private final Clock clock;
    private final AtomicLongArray heardMicros;

    /** Wraps {@code channel} of a group of {@code participants}, times read from {@code clock}. */
    public PeersHeard(MessageChannel channel, int participants, Clock clock) {
        this.channel = channel;
        this.clock = clock;
        this.heardMicros = new AtomicLongArray(participants);
        for (int i = 0; i < participants; i++) {
            heardMicros.set(i, NEVER);
        }
    }

    /** How many other participants were heard within the last {@code windowMicros}. */
    public int heardWithin(long windowMicros) {
        long now = clock.nowMicros();
        int heard = 0;
        for (int id = 0; id < heardMicros.length(); id++) {
            long at = heardMicros.get(id);
            if (at != NEVER && now - at <= windowMicros) {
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
            handler.onMessage(sender, payload);
            // Noted only once the handler took it: a payload it could not read says nothing of the peer.
            if (sender >= 0 && sender < heardMicros.length() && sender != selfId()) {
                heardMicros.set(sender, clock.nowMicros());
            }
        });
    }
}
