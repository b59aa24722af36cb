package org.starl.runtime.net;

import java.util.EnumMap;
import java.util.Map;

/**
 * A channel whose messages the test hands in: it keeps each kind's handler and sends nothing,
 * so a service under test hears exactly the peers the test makes up.
 */
public final class HandedInChannel implements MessageChannel {
    private final int selfId;
    private final Map<MessageKind, MessageHandler> handlers = new EnumMap<>(MessageKind.class);

    /** The channel of participant {@code selfId}. */
    public HandedInChannel(int selfId) {
        this.selfId = selfId;
    }

    /** Hands {@code payload} from {@code sender} to the handler subscribed to {@code kind}. */
    public void deliver(MessageKind kind, int sender, byte[] payload) {
        MessageHandler handler = handlers.get(kind);
        if (handler == null) {
            throw new IllegalStateException("nothing subscribed to " + kind);
        }
        handler.onMessage(sender, payload);
    }

    @Override
    public int selfId() {
        return selfId;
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
