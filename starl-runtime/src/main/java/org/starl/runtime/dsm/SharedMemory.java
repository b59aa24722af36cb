package org.starl.runtime.dsm;

import java.util.ArrayList;
import java.util.Collection;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import org.starl.runtime.net.MessageChannel;
import org.starl.runtime.net.MessageKind;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.Clock;
import org.starl.runtime.trace.TraceSink;

/**
 * One robot's replica of its group's shared variables (SEMANTICS §4): the distributed shared
 * memory over a {@link MessageChannel}.
 *
 * <ul>
 *   <li>A {@code sharedsw} slot carries (owner, version); a {@code sharedmw} variable carries
 *       (hybrid logical timestamp, writer id). A received value replaces the local copy only
 *       if its stamp is higher, so duplicates, delays and reordering change nothing and all
 *       replicas that received the same writes hold the same values ({@link Replica}).</li>
 *   <li>A write is visible locally at once. The writes of one effect are sent to every
 *       participant together, as one update, when {@link #publishPending()} is called at the
 *       end of the effect; {@link #discardPending()} undoes them instead if the effect failed
 *       ({@link PendingWrites}). A {@code sharedsw} write of the value its slot already holds
 *       changes nothing and sends nothing; a {@code sharedmw} write is always a new write,
 *       since it must win over the concurrent writes it follows.</li>
 *   <li>An update is as few datagrams as its entries fit ({@link UpdatePacking}).</li>
 *   <li>Anti-entropy repairs losses ({@link AntiEntropy}): every period this robot sends a
 *       random peer a summary of its replica, and replicas that differ exchange digests and
 *       the values they show missing.</li>
 *   <li>Reads return the local copy and never block.</li>
 * </ul>
 * Runs on the robot's clock, like everything that touches the robot's variables.
 */
public final class SharedMemory {
    private final MessageChannel channel;
    private final Clock clock;
    private final TraceSink trace;
    private final DsmConfig config;
    private final PendingWrites pending = new PendingWrites();
    private final Replica replica;
    private final AntiEntropy antiEntropy;

    /** Updates broadcast for effects; anti-entropy counts its own. */
    private long updatesPublished;

    /**
     * A replica for robot {@code channel.selfId()} of {@code participants}.
     *
     * @param random chooses the peer of each anti-entropy round
     */
    public SharedMemory(MessageChannel channel, int participants, Clock clock, RandomSource random,
                        TraceSink trace, DsmConfig config) {
        this.channel = channel;
        this.clock = clock;
        this.trace = trace;
        this.config = config;
        this.replica = new Replica(channel.selfId(), participants, clock, trace, config, pending);
        this.antiEntropy = new AntiEntropy(channel, participants, clock, random, config, replica);
        channel.subscribe(MessageKind.DSM_UPDATE, this::onUpdate);
        channel.subscribe(MessageKind.DSM_DIGEST, antiEntropy::onDigest);
    }

    /** Declares {@code sharedsw name[pid]: T = initial}: one slot per robot, each starting at {@code initial}. */
    public <T> SwVariable<T> singleWriter(String name, ValueType<T> type, T initial) {
        return replica.singleWriter(name, type, initial);
    }

    /** Declares {@code sharedmw name: T = initial}. */
    public <T> MwVariable<T> multiWriter(String name, ValueType<T> type, T initial) {
        return replica.multiWriter(name, type, initial);
    }

    /** Starts the periodic anti-entropy rounds, the first one a random fraction of a period from now. */
    public void start() {
        antiEntropy.start();
    }

    /** Stops the anti-entropy rounds. Received messages are still merged. */
    public void stop() {
        antiEntropy.stop();
    }

    /**
     * Sends the writes of the effect that just ran, as one update, and reports them to the
     * trace. Returns them, so that the lock service can hand an atomic effect's writes on
     * with the lock; {@link WriteSet#NONE} if the effect wrote nothing.
     */
    public WriteSet publishPending() {
        if (pending.isEmpty()) {
            return WriteSet.NONE;
        }
        long now = clock.nowMicros();
        List<SlotKey> written = pending.takeWritten();
        List<DsmMessages.Entry> entries = new ArrayList<>(written.size());
        for (SlotKey key : written) {
            DsmMessages.Entry entry = replica.entryOf(key);
            entries.add(entry);
            trace.shared(now, key.name(), key.slot(), entry.value());
        }
        List<byte[]> payloads = UpdatePacking.pack(entries, config.maxPayloadBytes());
        for (byte[] payload : payloads) {
            channel.broadcast(MessageKind.DSM_UPDATE, payload);
            updatesPublished++;
        }
        return WriteSet.of(payloads);
    }

    /** Undoes the writes of an effect that failed: they are neither kept nor sent. */
    public void discardPending() {
        for (DsmMessages.Entry before : pending.takeUndo()) {
            replica.restore(before);
        }
    }

    /**
     * Merges writes (as {@link #publishPending()} returns them) received by another route than
     * the shared memory's own messages, and returns the names of the variables they carry. All
     * payloads are decoded before any is merged, so a malformed one changes nothing.
     *
     * @throws org.starl.runtime.codec.MalformedPayloadException if a payload is malformed
     */
    public Set<String> mergeUpdates(WriteSet writes) {
        List<List<DsmMessages.Entry>> decoded = new ArrayList<>(writes.payloads().size());
        for (byte[] payload : writes.payloads()) {
            decoded.add(UpdatePacking.unpack(payload));
        }
        Set<String> names = new TreeSet<>();
        long now = clock.nowMicros();
        for (List<DsmMessages.Entry> entries : decoded) {
            for (DsmMessages.Entry entry : entries) {
                names.add(entry.key().name());
                replica.merge(entry, now);
            }
        }
        return names;
    }

    /** This replica's written slots of the variables {@code names}, packed as a write set. */
    public WriteSet encodeVariables(Collection<String> names) {
        return WriteSet.of(UpdatePacking.pack(replica.writtenEntries(names), config.maxPayloadBytes()));
    }

    /** Counters since this replica was created. */
    public DsmStats stats() {
        return new DsmStats(updatesPublished + antiEntropy.updatesSent(), antiEntropy.digestsSent(),
                replica.entriesApplied(), replica.entriesStale(), replica.entriesRejected(), replica.unknownVariables(),
                antiEntropy.digestsReceived());
    }

    /**
     * Every slot's current value, by {@code name} for sharedmw and {@code name[i]} for sharedsw,
     * in key order: what tests and the simulator compare across replicas.
     */
    public Map<String, Object> view() {
        return replica.view();
    }

    /**
     * How many slots this replica keeps in memory: only those that hold a write. A slot at its
     * initial value costs nothing, so in a group of n robots of which k wrote a {@code sharedsw}
     * variable, the replica holds k of its slots, not n.
     */
    public int slotsHeld() {
        return replica.slotsHeld();
    }

    /** The stamp this replica holds for one slot; for tests of the merge rules. */
    Stamp stampOf(String name, int slot) {
        return replica.entryOf(new SlotKey(name, slot)).stamp();
    }

    /** Merges an update as if it had arrived from {@code sender}; for tests of the merge rules. */
    void onUpdateForTest(int sender, byte[] payload) {
        onUpdate(sender, payload);
    }

    private void onUpdate(int sender, byte[] payload) {
        List<DsmMessages.Entry> entries = UpdatePacking.unpack(payload);
        long now = clock.nowMicros();
        for (DsmMessages.Entry entry : entries) {
            replica.merge(entry, now);
        }
    }
}
