package org.starl.runtime.coord;

import java.util.BitSet;
import java.util.Map;
import java.util.TreeMap;
import org.starl.runtime.codec.ByteReader;
import org.starl.runtime.codec.ByteWriter;
import org.starl.runtime.net.MessageChannel;
import org.starl.runtime.net.MessageKind;
import org.starl.runtime.time.Clock;

/**
 * Set consensus, {@code propose(k, v)} / {@code decided(k)} / {@code decision(k)}: for each key,
 * every robot that decides decides the same value, one of the values proposed.
 *
 * <p>Leader-driven agreement over the failure detector (a rotating-coordinator protocol with
 * the coordinator given by {@link LeaderElection}):
 * <ol>
 *   <li>A robot that proposes sends its proposal to the leader, again every retry period until
 *       it decides.</li>
 *   <li>The leader picks a value for the key: the value it has already accepted (from an
 *       earlier leader), otherwise the first proposal it received, and broadcasts an
 *       <em>accept</em> for it every retry period (one broadcast is one round).</li>
 *   <li>A robot accepts the value of an accept that comes from the robot it takes for the
 *       leader, and acknowledges it, again every retry period until it decides.</li>
 *   <li>The leader decides once every robot it trusts has acknowledged its value, and tells
 *       everyone; a robot that has decided answers any later proposal, accept or
 *       acknowledgement for the key with the decision.</li>
 * </ol>
 * A value is decided only once every trusted robot has accepted it, so a later leader (which
 * was one of them) already holds it and picks it again: with an accurate failure detector the
 * decision is unique whatever number of robots crash, up to numBots()-1. Liveness: once the
 * robots agree on a live leader and messages flow, every live robot that proposed or accepted
 * decides.
 */
public final class SetConsensus {
    private static final int DECIDE_REPEATS = 10;

    private final MessageChannel channel;
    private final int selfId;
    private final Clock clock;
    private final CoordConfig config;
    private final FailureDetector detector;
    private final LeaderElection election;
    private final TreeMap<Long, Key> keys = new TreeMap<>();
    private Clock.TaskHandle task;
    private long acceptRounds;

    /** Consensus for robot {@code channel.selfId()}, led by {@code election}'s leader. */
    public SetConsensus(MessageChannel channel, Clock clock, CoordConfig config, FailureDetector detector,
                        LeaderElection election) {
        this.channel = channel;
        this.selfId = channel.selfId();
        this.clock = clock;
        this.config = config;
        this.detector = detector;
        this.election = election;
        channel.subscribe(MessageKind.CONSENSUS_PROPOSE, (sender, payload) -> onPropose(sender, read(payload)));
        channel.subscribe(MessageKind.CONSENSUS_ACCEPT, (sender, payload) -> onAccept(sender, read(payload)));
        channel.subscribe(MessageKind.CONSENSUS_ACK, (sender, payload) -> onAck(sender, read(payload)));
        channel.subscribe(MessageKind.CONSENSUS_DECIDE, (sender, payload) -> onDecide(read(payload)));
    }

    /** Starts the retries. */
    public void start() {
        if (task == null) {
            task = clock.schedulePeriodic(config.lockRetryMicros(), config.lockRetryMicros(), this::tick);
        }
    }

    /** Stops the retries. */
    public void stop() {
        if (task != null) {
            task.cancel();
            task = null;
        }
    }

    /** {@code propose(k, v)}: proposes {@code value} for {@code key}; only the first proposal for a key counts. */
    public void propose(long key, long value) {
        Key state = key(key);
        if (state.proposal == null) {
            state.proposal = value;
            sendProposal(key, state);
        }
    }

    /** {@code decided(k)}: true once this robot knows the decision for {@code key}. */
    public boolean decided(long key) {
        Key state = keys.get(key);
        return state != null && state.decision != null;
    }

    /** {@code decision(k)}: the decided value for {@code key}, or 0 if none is known yet. */
    public long decision(long key) {
        Key state = keys.get(key);
        return state == null || state.decision == null ? 0 : state.decision;
    }

    /**
     * How many keys this robot proposed or accepted a value for and has not learned the
     * decision of: the consensus it still takes part in. Read-only.
     */
    public int undecidedKeys() {
        int count = 0;
        for (Key state : keys.values()) {
            if (state.decision == null && (state.proposal != null || state.accepted != null)) {
                count++;
            }
        }
        return count;
    }

    /** Accept broadcasts this robot has sent as leader: rounds of the protocol. */
    public long acceptRounds() {
        return acceptRounds;
    }

    private Key key(long key) {
        return keys.computeIfAbsent(key, k -> new Key());
    }

    private void sendProposal(long key, Key state) {
        int leader = election.leader();
        if (leader == selfId) {
            onPropose(selfId, new Value(key, state.proposal));
        } else if (leader >= 0) {
            channel.send(leader, MessageKind.CONSENSUS_PROPOSE, write(key, state.proposal));
        }
    }

    private void onPropose(int sender, Value message) {
        Key state = key(message.key());
        if (state.decision != null) {
            reply(sender, MessageKind.CONSENSUS_DECIDE, message.key(), state.decision);
            return;
        }
        if (election.leader() != selfId) {
            return;
        }
        if (state.choice == null) {
            state.choice = state.accepted != null ? state.accepted : message.value();
            state.accepted = state.choice;
            state.acks.clear();
            state.acks.set(selfId);
            broadcastAccept(message.key(), state);
        }
    }

    private void onAccept(int sender, Value message) {
        Key state = key(message.key());
        if (state.decision != null) {
            reply(sender, MessageKind.CONSENSUS_DECIDE, message.key(), state.decision);
            return;
        }
        if (sender != election.leader()) {
            return;
        }
        state.accepted = message.value();
        state.acceptedFrom = sender;
        channel.send(sender, MessageKind.CONSENSUS_ACK, write(message.key(), message.value()));
    }

    private void onAck(int sender, Value message) {
        Key state = keys.get(message.key());
        if (state == null) {
            return;
        }
        if (state.decision != null) {
            reply(sender, MessageKind.CONSENSUS_DECIDE, message.key(), state.decision);
            return;
        }
        if (state.choice != null && state.choice == message.value() && election.leader() == selfId
                && sender >= 0 && sender < detector.participants()) {
            state.acks.set(sender);
            tryDecide(message.key(), state);
        }
    }

    private void onDecide(Value message) {
        Key state = key(message.key());
        if (state.decision == null) {
            state.decision = message.value();
        }
    }

    private void tryDecide(long key, Key state) {
        if (!detector.settled()) {
            return;
        }
        for (int id : detector.trusted()) {
            if (!state.acks.get(id)) {
                return;
            }
        }
        state.decision = state.choice;
        state.decideRepeats = DECIDE_REPEATS;
        channel.broadcast(MessageKind.CONSENSUS_DECIDE, write(key, state.decision));
    }

    private void broadcastAccept(long key, Key state) {
        channel.broadcast(MessageKind.CONSENSUS_ACCEPT, write(key, state.choice));
        acceptRounds++;
        tryDecide(key, state);
    }

    private void reply(int sender, MessageKind kind, long key, long value) {
        if (sender != selfId) {
            channel.send(sender, kind, write(key, value));
        }
    }

    private void tick() {
        boolean leading = election.leader() == selfId;
        for (Map.Entry<Long, Key> entry : keys.entrySet()) {
            long key = entry.getKey();
            Key state = entry.getValue();
            if (!leading) {
                // A leader's choice and acknowledgements are only good while it leads.
                state.choice = null;
            }
            if (state.decision != null) {
                if (state.decideRepeats > 0 && leading) {
                    state.decideRepeats--;
                    channel.broadcast(MessageKind.CONSENSUS_DECIDE, write(key, state.decision));
                }
                continue;
            }
            if (leading) {
                if (state.choice == null && (state.accepted != null || state.proposal != null)) {
                    onPropose(selfId, new Value(key, state.accepted != null ? state.accepted : state.proposal));
                } else if (state.choice != null) {
                    broadcastAccept(key, state);
                }
            } else {
                if (state.proposal != null) {
                    sendProposal(key, state);
                }
                if (state.accepted != null && state.acceptedFrom == election.leader()) {
                    channel.send(state.acceptedFrom, MessageKind.CONSENSUS_ACK, write(key, state.accepted));
                }
            }
        }
    }

    private static byte[] write(long key, long value) {
        return new ByteWriter(20).writeZigZag(key).writeZigZag(value).toByteArray();
    }

    private static Value read(byte[] payload) {
        ByteReader in = new ByteReader(payload);
        Value value = new Value(in.readZigZag(), in.readZigZag());
        in.expectEnd();
        return value;
    }

    /** A (key, value) message. */
    private record Value(long key, long value) {
    }

    /** What this robot knows of one key. */
    private static final class Key {
        Long proposal;
        Long accepted;
        int acceptedFrom = -1;
        /** The leader's value for the key, while this robot leads. */
        Long choice;
        final BitSet acks = new BitSet();
        Long decision;
        int decideRepeats;
    }
}
