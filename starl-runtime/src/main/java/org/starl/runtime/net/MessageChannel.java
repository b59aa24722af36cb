package org.starl.runtime.net;

/**
 * Authenticated messages between the participants of one group: what the shared memory and
 * the coordination services talk over. {@link Messenger} implements it over a {@link Transport}.
 */
public interface MessageChannel {

    /** This robot's participant id. */
    int selfId();

    /** Sends a message of {@code kind} to every other participant. */
    void broadcast(MessageKind kind, byte[] payload);

    /** Sends a message of {@code kind} to participant {@code peerId}. */
    void send(int peerId, MessageKind kind, byte[] payload);

    /** Sets the handler of messages of {@code kind}; it runs on the robot's clock. */
    void subscribe(MessageKind kind, MessageHandler handler);

    /** Handles one accepted (authentic, fresh, well-formed) message. */
    @FunctionalInterface
    interface MessageHandler {
        /**
         * @param senderId the participant that sent it
         * @param payload  the payload bytes; the handler must treat them as untrusted in shape
         *                 (well-authenticated peers can still run other versions)
         */
        void onMessage(int senderId, byte[] payload);
    }
}
