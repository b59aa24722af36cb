package org.starl.runtime.net;

import java.util.EnumMap;
import java.util.Map;
import java.util.Objects;

/**
 * The {@link MessageChannel} of one robot over a {@link Transport}: frames, authenticates and
 * numbers outgoing messages with a {@link FrameCodec}; checks every incoming datagram and
 * hands accepted ones to the handler subscribed for their kind.
 *
 * <p>Nothing a peer sends can crash the robot: rejected datagrams and handlers that throw
 * are counted in {@link #stats()} and otherwise ignored. Like the codec, a messenger belongs
 * to one robot and is used only on its clock (where the transport delivers).
 */
public final class Messenger implements MessageChannel {
    private final Transport transport;
    private final FrameCodec codec;
    private final SequenceCounter sequences;
    private final Map<MessageKind, MessageHandler> handlers = new EnumMap<>(MessageKind.class);
    private final long[] rejected = new long[RejectReason.values().length];
    private long sent;
    private long accepted;
    private long unhandled;

    /**
     * A messenger that becomes {@code transport}'s receiver.
     *
     * @param bootEpoch when this run of the robot started, in seconds since the Unix epoch
     *                  (0 in simulation), 0..2<sup>32</sup>-1: it makes sequence numbers of a
     *                  restarted robot higher than those of its previous run
     * @throws IllegalArgumentException if the transport and the codec disagree on the robot's id
     */
    public Messenger(Transport transport, FrameCodec codec, long bootEpoch) {
        this.transport = Objects.requireNonNull(transport, "transport");
        this.codec = Objects.requireNonNull(codec, "codec");
        if (transport.selfId() != codec.selfId()) {
            throw new IllegalArgumentException(
                    "transport is participant " + transport.selfId() + " but codec is " + codec.selfId());
        }
        this.sequences = new SequenceCounter(bootEpoch);
        transport.setReceiver(this::onDatagram);
    }

    @Override
    public int selfId() {
        return codec.selfId();
    }

    /**
     * {@inheritDoc}
     *
     * @throws IllegalArgumentException if the payload exceeds {@link FrameCodec#MAX_PAYLOAD_BYTES}
     */
    @Override
    public void broadcast(MessageKind kind, byte[] payload) {
        transport.broadcast(codec.encode(kind, sequences.next(), payload));
        sent++;
    }

    /**
     * {@inheritDoc}
     *
     * @throws IllegalArgumentException if the payload exceeds {@link FrameCodec#MAX_PAYLOAD_BYTES}
     */
    @Override
    public void send(int peerId, MessageKind kind, byte[] payload) {
        transport.send(peerId, codec.encode(kind, sequences.next(), payload));
        sent++;
    }

    @Override
    public void subscribe(MessageKind kind, MessageHandler handler) {
        handlers.put(Objects.requireNonNull(kind, "kind"), Objects.requireNonNull(handler, "handler"));
    }

    /** The counters so far, with the transport's. */
    public MessengerStats stats() {
        Map<RejectReason, Long> byReason = new EnumMap<>(RejectReason.class);
        for (RejectReason reason : RejectReason.values()) {
            byReason.put(reason, rejected[reason.ordinal()]);
        }
        return new MessengerStats(sent, accepted, unhandled, byReason, transport.stats());
    }

    private void onDatagram(byte[] datagram) {
        DecodeResult result = codec.decode(datagram);
        if (result instanceof DecodeResult.Rejected rejection) {
            rejected[rejection.reason().ordinal()]++;
            return;
        }
        Frame frame = ((DecodeResult.Accepted) result).frame();
        MessageHandler handler = handlers.get(frame.kind());
        if (handler == null) {
            unhandled++;
            return;
        }
        try {
            handler.onMessage(frame.senderId(), frame.payload());
            accepted++;
        } catch (RuntimeException e) {
            // An authentic peer running another version can still send a payload this one
            // cannot parse; that must cost one message, not the robot.
            rejected[RejectReason.MALFORMED_PAYLOAD.ordinal()]++;
        }
    }
}
