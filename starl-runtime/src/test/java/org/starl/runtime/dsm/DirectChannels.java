package org.starl.runtime.dsm;

import java.util.ArrayList;
import java.util.EnumMap;
import java.util.List;
import java.util.Map;
import java.util.function.Predicate;
import org.starl.runtime.net.MessageChannel;
import org.starl.runtime.net.MessageKind;
import org.starl.runtime.time.Clock;

/**
 * Message channels of n robots joined directly: every message is recorded, and delivered as a
 * task of the shared clock unless the drop rule says otherwise. For unit tests of the shared
 * memory; the full stack with codec and faults is tested over the SimulatedRadio.
 */
final class DirectChannels {
    /** A message as sent: to a peer, or to every other robot when {@code to} is -1. */
    record Sent(int from, int to, MessageKind kind, byte[] payload) {
    }

    private final Clock clock;
    private final List<Channel> channels = new ArrayList<>();
    private final List<Sent> log = new ArrayList<>();
    private Predicate<Sent> drop = sent -> false;

    DirectChannels(Clock clock, int robots) {
        this.clock = clock;
        for (int id = 0; id < robots; id++) {
            channels.add(new Channel(id));
        }
    }

    MessageChannel channel(int id) {
        return channels.get(id);
    }

    void dropWhen(Predicate<Sent> rule) {
        drop = rule;
    }

    List<Sent> log() {
        return log;
    }

    /** Hands {@code payload} to robot {@code to}'s handler at once, as if {@code from} had sent it. */
    void deliverNow(int from, int to, MessageKind kind, byte[] payload) {
        MessageChannel.MessageHandler handler = channels.get(to).handlers.get(kind);
        if (handler != null) {
            handler.onMessage(from, payload);
        }
    }

    private void route(Sent sent) {
        log.add(sent);
        if (drop.test(sent)) {
            return;
        }
        for (Channel target : channels) {
            if (target.id != sent.from() && (sent.to() == -1 || sent.to() == target.id)) {
                clock.execute(() -> deliverNow(sent.from(), target.id, sent.kind(), sent.payload()));
            }
        }
    }

    private final class Channel implements MessageChannel {
        final int id;
        final Map<MessageKind, MessageHandler> handlers = new EnumMap<>(MessageKind.class);

        Channel(int id) {
            this.id = id;
        }

        @Override
        public int selfId() {
            return id;
        }

        @Override
        public void broadcast(MessageKind kind, byte[] payload) {
            route(new Sent(id, -1, kind, payload));
        }

        @Override
        public void send(int peerId, MessageKind kind, byte[] payload) {
            route(new Sent(id, peerId, kind, payload));
        }

        @Override
        public void subscribe(MessageKind kind, MessageHandler handler) {
            handlers.put(kind, handler);
        }
    }
}
