package org.starl.runtime.net;

import org.starl.runtime.time.Clock;
import org.starl.runtime.util.IdLongTable;

/**
 * A robot's message channel that notes when each peer was last heard: when a handler took an
 * authentic message from it (shared-memory digests go out every 200 ms, so a live peer is heard
 * often). A real robot's status — {@code starl run}'s status line, the phone's notification —
 * says how many peers were heard recently. Keeps one time for each peer ever heard, so in a
 * large group it costs memory for the robots in radio range, not for the whole group.
 * Readable from any thread.
 */
public final class PeersHeard implements MessageChannel {
    private final MessageChannel channel;
    private final Clock clock;
    private final int participants;
    /** Guarded by itself: a status thread reads it while the robot's thread writes. */
    private final IdLongTable heardMicros;

    /** Wraps {@code channel} of a group of {@code participants}, times read from {@code clock}. */
    public PeersHeard(MessageChannel channel, int participants, Clock clock) {
        this.channel = channel;
        this.clock = clock;
        this.participants = participants;
        this.heardMicros = new IdLongTable(Math.max(1, participants));
    }

    /** How many other participants were heard within the last {@code windowMicros}. */
    public int heardWithin(long windowMicros) {
        long now = clock.nowMicros();
        int heard = 0;
        synchronized (heardMicros) {
            for (int position = 0; position < heardMicros.size(); position++) {
                if (now - heardMicros.valueAt(position) <= windowMicros) {
                    heard++;
                }
            }
        }
        return heard;
    }

    /** How many other participants were ever heard: the peers this channel keeps a time for. */
    public int peersKnown() {
        synchronized (heardMicros) {
            return heardMicros.size();
        }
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
            if (sender >= 0 && sender < participants && sender != selfId()) {
                long now = clock.nowMicros();
                synchronized (heardMicros) {
                    heardMicros.put(sender, now);
                }
            }
        });
    }
}
