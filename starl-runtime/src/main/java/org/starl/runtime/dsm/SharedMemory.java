package org.starl.runtime.dsm;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.BitSet;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import org.starl.runtime.codec.ByteWriter;
import org.starl.runtime.net.MessageChannel;
import org.starl.runtime.net.MessageKind;
import org.starl.runtime.program.StarlRuntimeError;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.Clock;
import org.starl.runtime.trace.TraceSink;
import org.starl.runtime.util.Lists;

/**
 * One robot's replica of its group's shared variables (SEMANTICS §4): the distributed shared
 * memory over a {@link MessageChannel}.
 *
 * <ul>
 *   <li>A {@code sharedsw} slot carries (owner, version); a {@code sharedmw} variable carries
 *       (hybrid logical timestamp, writer id). A received value replaces the local copy only
 *       if its stamp is higher, so duplicates, delays and reordering change nothing and all
 *       replicas that received the same writes hold the same values.</li>
 *   <li>A write is visible locally at once. The writes of one effect are sent to every
 *       participant together, as one update, when {@link #publishPending()} is called at the
 *       end of the effect; {@link #discardPending()} undoes them instead if the effect failed.
 *       A {@code sharedsw} write of the value its slot already holds changes nothing and sends
 *       nothing; a {@code sharedmw} write is always a new write, since it must win over the
 *       concurrent writes it follows.</li>
 *   <li>Anti-entropy repairs losses: every period this robot sends a random peer a summary
 *       of its replica (how many slots hold writes, and the XOR of a hash of each one's name,
 *       slot and stamp, kept up to date with every write). A peer whose summary is the same
 *       does nothing; one whose differs answers with digests of the stamps it holds, and the
 *       digests are answered with the values they show missing or older and, if they show
 *       the peer holds something newer, with digests the other way.</li>
 *   <li>Reads return the local copy and never block.</li>
 * </ul>
 * Runs on the robot's clock, like everything that touches the robot's variables.
 */
public final class SharedMemory {
    private final MessageChannel channel;
    private final int selfId;
    private final int participants;
    private final Clock clock;
    private final RandomSource random;
    private final TraceSink trace;
    private final DsmConfig config;

    private final TreeMap<String, Variable<?>> variables = new TreeMap<>();
    private final HybridLogicalClock hlc = new HybridLogicalClock();
    /** Slots written by the effect now running, with what they held before it. */
    private final TreeMap<SlotKey, Undo> pending = new TreeMap<>();
    private long lastVersion;
    /** The summary of this replica, kept up to date with every write: see {@link DsmMessages.Summary}. */
    private long writtenSlots;
    private long summaryHash;
    private Clock.TaskHandle antiEntropyTask;

    private long updatesSent;
    private long digestsSent;
    private long entriesApplied;
    private long entriesStale;
    private long entriesRejected;
    private long unknownVariables;
    private long digestsReceived;

    /**
     * A replica for robot {@code channel.selfId()} of {@code participants}.
     *
     * @param random chooses the peer of each anti-entropy round
     */
    public SharedMemory(MessageChannel channel, int participants, Clock clock, RandomSource random,
                        TraceSink trace, DsmConfig config) {
        this.channel = channel;
        this.selfId = channel.selfId();
        this.participants = participants;
        this.clock = clock;
        this.random = random;
        this.trace = trace;
        this.config = config;
        this.lastVersion = config.versionEpoch() << 32;
        channel.subscribe(MessageKind.DSM_UPDATE, this::onUpdate);
        channel.subscribe(MessageKind.DSM_DIGEST, this::onDigest);
    }

    /** Declares {@code sharedsw name[pid]: T = initial}: one slot per robot, each starting at {@code initial}. */
    public <T> SwVariable<T> singleWriter(String name, ValueType<T> type, T initial) {
        SingleWriter<T> variable = new SingleWriter<>(name, type, type.canonical(initial));
        declare(variable);
        return variable;
    }

    /** Declares {@code sharedmw name: T = initial}. */
    public <T> MwVariable<T> multiWriter(String name, ValueType<T> type, T initial) {
        MultiWriter<T> variable = new MultiWriter<>(name, type, type.canonical(initial));
        declare(variable);
        return variable;
    }

    private void declare(Variable<?> variable) {
        if (variables.putIfAbsent(variable.name, variable) != null) {
            throw new IllegalArgumentException("shared variable '" + variable.name + "' is declared twice");
        }
    }

    /** Starts the periodic anti-entropy rounds, the first one a random fraction of a period from now. */
    public void start() {
        if (antiEntropyTask == null && participants > 1) {
            long period = config.antiEntropyPeriodMicros();
            long offset = (long) (random.nextDouble() * period);
            antiEntropyTask = clock.schedulePeriodic(offset, period, this::sendDigest);
        }
    }

    /** Stops the anti-entropy rounds. Received messages are still merged. */
    public void stop() {
        if (antiEntropyTask != null) {
            antiEntropyTask.cancel();
            antiEntropyTask = null;
        }
    }

    /** Sends the writes of the effect that just ran, as one update, and reports them to the trace. */
    public void publishPending() {
        publishPendingUpdates();
    }

    /**
     * Like {@link #publishPending()}, and also returns the update payloads it broadcast, so that
     * the lock service can hand an atomic effect's writes on with the lock.
     */
    public List<byte[]> publishPendingUpdates() {
        if (pending.isEmpty()) {
            return new ArrayList<>();
        }
        long now = clock.nowMicros();
        List<DsmMessages.Entry> entries = new ArrayList<>(pending.size());
        for (SlotKey key : pending.keySet()) {
            Variable<?> variable = variables.get(key.name());
            int index = variable.index(key.slot());
            entries.add(new DsmMessages.Entry(key, variable.stamps[index], variable.values[index]));
            trace.shared(now, key.name(), key.slot(), variable.values[index]);
        }
        pending.clear();
        List<byte[]> payloads = encodeUpdates(entries);
        for (byte[] payload : payloads) {
            channel.broadcast(MessageKind.DSM_UPDATE, payload);
            updatesSent++;
        }
        return payloads;
    }

    /**
     * Merges update payloads (as {@link #publishPendingUpdates()} returns them) received by
     * another route than the DSM's own messages, and returns the names of the variables they
     * carry. All payloads are decoded before any is merged, so a malformed one changes nothing.
     *
     * @throws org.starl.runtime.codec.MalformedPayloadException if a payload is malformed
     */
    public java.util.Set<String> mergeUpdates(List<byte[]> payloads) {
        List<List<DsmMessages.Entry>> decoded = new ArrayList<>(payloads.size());
        for (byte[] payload : payloads) {
            decoded.add(DsmMessages.readUpdate(payload));
        }
        java.util.Set<String> names = new java.util.TreeSet<>();
        long now = clock.nowMicros();
        for (List<DsmMessages.Entry> entries : decoded) {
            for (DsmMessages.Entry entry : entries) {
                names.add(entry.key().name());
                merge(entry, now);
            }
        }
        return names;
    }

    /** This replica's written slots of the variables {@code names}, as update payloads. */
    public List<byte[]> encodeVariables(java.util.Collection<String> names) {
        List<DsmMessages.Entry> entries = new ArrayList<>();
        for (String name : new java.util.TreeSet<>(names)) {
            Variable<?> variable = variables.get(name);
            if (variable == null) {
                continue;
            }
            for (int index = 0; index < variable.values.length; index++) {
                if (variable.stamps[index] != Stamp.INITIAL) {
                    entries.add(new DsmMessages.Entry(new SlotKey(name, variable.slotOf(index)), variable.stamps[index],
                            variable.values[index]));
                }
            }
        }
        return encodeUpdates(entries);
    }

    /** Undoes the writes of an effect that failed: they are neither kept nor sent. */
    public void discardPending() {
        for (Map.Entry<SlotKey, Undo> write : pending.entrySet()) {
            Variable<?> variable = variables.get(write.getKey().name());
            int index = variable.index(write.getKey().slot());
            setSlot(variable, index, write.getValue().value(), write.getValue().stamp());
        }
        pending.clear();
    }

    /** Counters since this replica was created. */
    public DsmStats stats() {
        return new DsmStats(updatesSent, digestsSent, entriesApplied, entriesStale, entriesRejected,
                unknownVariables, digestsReceived);
    }

    /**
     * Every slot's current value, by {@code name} for sharedmw and {@code name[i]} for sharedsw,
     * in key order: what tests and the simulator compare across replicas.
     */
    public Map<String, Object> view() {
        Map<String, Object> view = new LinkedHashMap<>();
        for (Variable<?> variable : variables.values()) {
            for (int index = 0; index < variable.values.length; index++) {
                int slot = variable.slotOf(index);
                view.put(slot == SlotKey.MULTI_WRITER ? variable.name : variable.name + "[" + slot + "]",
                        variable.values[index]);
            }
        }
        return view;
    }

    /** The stamp this replica holds for one slot; for tests of the merge rules. */
    Stamp stampOf(String name, int slot) {
        Variable<?> variable = variables.get(name);
        return variable.stamps[variable.index(slot)];
    }

    /** Merges an update as if it had arrived from {@code sender}; for tests of the merge rules. */
    void onUpdateForTest(int sender, byte[] payload) {
        onUpdate(sender, payload);
    }

    // ---- writes -------------------------------------------------------------------------

    private void write(Variable<?> variable, int slot, Object value, Stamp stamp) {
        int index = variable.index(slot);
        pending.putIfAbsent(new SlotKey(variable.name, slot), new Undo(variable.values[index], variable.stamps[index]));
        setSlot(variable, index, value, stamp);
    }

    private Object checkedValue(Variable<?> variable, Object value) {
        Object canonical = variable.type.canonical(value);
        if (!(canonical instanceof Long || canonical instanceof Double || canonical instanceof Boolean)) {
            ByteWriter probe = new ByteWriter(64);
            ValueCodec.write(probe, canonical);
            int limit = config.maxPayloadBytes() - variable.name.length() - 32;
            if (probe.size() > limit) {
                throw new StarlRuntimeError("the value written to shared variable '" + variable.name + "' is too large to "
                        + "share: " + probe.size() + " bytes encoded, at most " + limit);
            }
        }
        return canonical;
    }

    // ---- messages -----------------------------------------------------------------------

    private void broadcastEntries(List<DsmMessages.Entry> entries) {
        for (byte[] payload : encodeUpdates(entries)) {
            channel.broadcast(MessageKind.DSM_UPDATE, payload);
            updatesSent++;
        }
    }

    private void sendEntries(int peer, List<DsmMessages.Entry> entries) {
        for (byte[] payload : encodeUpdates(entries)) {
            channel.send(peer, MessageKind.DSM_UPDATE, payload);
            updatesSent++;
        }
    }

    /** Packs entries into as few payloads as fit; an entry never straddles two. */
    private List<byte[]> encodeUpdates(List<DsmMessages.Entry> entries) {
        List<byte[]> payloads = new ArrayList<>();
        int start = 0;
        while (start < entries.size()) {
            ByteWriter body = new ByteWriter(256);
            String previous = null;
            int end = start;
            while (end < entries.size()) {
                int before = body.size();
                DsmMessages.writeEntry(body, entries.get(end), previous);
                if (body.size() + 10 > config.maxPayloadBytes() && end > start) {
                    body.truncate(before);
                    break;
                }
                previous = entries.get(end).key().name();
                end++;
            }
            ByteWriter payload = new ByteWriter(body.size() + 10);
            DsmMessages.writeUpdateHeader(payload, end - start);
            payload.writeBytes(body.toByteArray());
            payloads.add(payload.toByteArray());
            start = end;
        }
        return payloads;
    }

    private void onUpdate(int sender, byte[] payload) {
        List<DsmMessages.Entry> entries = DsmMessages.readUpdate(payload);
        long now = clock.nowMicros();
        for (DsmMessages.Entry entry : entries) {
            merge(entry, now);
        }
    }

    private void merge(DsmMessages.Entry entry, long now) {
        Variable<?> variable = variables.get(entry.key().name());
        if (variable == null) {
            unknownVariables++;
            return;
        }
        int slot = entry.key().slot();
        if (!variable.isValidStamp(slot, entry.stamp()) || !variable.type.accepts(entry.value())) {
            entriesRejected++;
            return;
        }
        Object value = variable.type.canonical(entry.value());
        int index = variable.index(slot);
        if (variable instanceof MultiWriter) {
            hlc.observe(entry.stamp().major());
        } else if (slot == selfId && entry.stamp().major() > lastVersion) {
            // Our own slot, written by an earlier life of this robot: continue above it.
            lastVersion = entry.stamp().major();
        }
        if (!entry.stamp().isNewerThan(variable.stamps[index])) {
            entriesStale++;
            return;
        }
        boolean changed = !value.equals(variable.values[index]);
        setSlot(variable, index, value, entry.stamp());
        entriesApplied++;
        if (changed) {
            trace.shared(now, variable.name, slot, value);
        }
    }

    /** One anti-entropy round: a summary to a random peer, who answers only if the replicas differ. */
    private void sendDigest() {
        channel.send(randomPeer(), MessageKind.DSM_DIGEST,
                DsmMessages.writeSummary(new DsmMessages.Summary(writtenSlots, summaryHash)));
        digestsSent++;
    }

    /** Full digests of every written slot, as many datagrams as it takes, asking for an echo. */
    private void sendFullDigests(int peer) {
        SlotKey from = firstKey();
        while (from != null) {
            DigestBuild digest = buildDigest(from, null, true);
            channel.send(peer, MessageKind.DSM_DIGEST, digest.payload);
            digestsSent++;
            from = digest.next;
        }
    }

    private void setSlot(Variable<?> variable, int index, Object value, Stamp stamp) {
        Stamp old = variable.stamps[index];
        if (old != Stamp.INITIAL) {
            summaryHash ^= slotHash(variable, index, old);
            writtenSlots--;
        }
        variable.set(index, value, stamp);
        if (stamp != Stamp.INITIAL) {
            summaryHash ^= slotHash(variable, index, stamp);
            writtenSlots++;
        }
    }

    /** A well-mixed 64-bit hash of (name, slot, stamp), the same on every robot. */
    private static long slotHash(Variable<?> variable, int index, Stamp stamp) {
        long h = variable.nameHash;
        h = mix(h ^ variable.slotOf(index));
        h = mix(h ^ stamp.major());
        return mix(h ^ stamp.writer());
    }

    private static long mix(long z) {
        z = (z ^ (z >>> 30)) * 0xbf58476d1ce4e5b9L;
        z = (z ^ (z >>> 27)) * 0x94d049bb133111ebL;
        return z ^ (z >>> 31);
    }

    private int randomPeer() {
        int pick = random.nextInt(participants - 1);
        return pick >= selfId ? pick + 1 : pick;
    }

    private void onDigest(int sender, byte[] payload) {
        digestsReceived++;
        if (DsmMessages.isSummary(payload)) {
            DsmMessages.Summary theirs = DsmMessages.readSummary(payload);
            if (theirs.count() != writtenSlots || theirs.hash() != summaryHash) {
                sendFullDigests(sender);
            }
            return;
        }
        DsmMessages.Digest digest = DsmMessages.readDigest(payload);
        Map<SlotKey, Stamp> theirs = new HashMap<>(2 * digest.versions().size() + 1);
        for (DsmMessages.Version version : digest.versions()) {
            theirs.put(version.key(), version.stamp());
        }
        List<DsmMessages.Entry> missing = new ArrayList<>();
        SlotKey to = digest.to();
        forEachWrittenSlot(digest.from(), (variable, index) -> {
            int slot = variable.slotOf(index);
            if (to != null && compare(variable.name, slot, to) > 0) {
                return false;
            }
            Stamp mine = variable.stamps[index];
            if (mine == Stamp.INITIAL) {
                return true;
            }
            SlotKey key = new SlotKey(variable.name, slot);
            if (mine.isNewerThan(theirs.getOrDefault(key, Stamp.INITIAL))) {
                missing.add(new DsmMessages.Entry(key, mine, variable.values[index]));
            }
            return true;
        });
        if (!missing.isEmpty()) {
            sendEntries(sender, missing);
        }
        if (digest.echo() && senderHoldsNewer(digest)) {
            channel.send(sender, MessageKind.DSM_DIGEST, buildDigest(digest.from(), digest.to(), false).payload);
            digestsSent++;
        }
    }

    private boolean senderHoldsNewer(DsmMessages.Digest digest) {
        for (DsmMessages.Version version : digest.versions()) {
            Variable<?> variable = variables.get(version.key().name());
            if (variable != null && variable.isValidStamp(version.key().slot(), version.stamp())
                    && version.stamp().isNewerThan(variable.stamps[variable.index(version.key().slot())])) {
                return true;
            }
        }
        return false;
    }

    /** A digest's payload, and the first slot it had no room for (null if it covered all it was asked to). */
    private record DigestBuild(byte[] payload, SlotKey next) {
    }

    /**
     * A digest of the non-initial stamps from {@code from} to {@code last} inclusive (null: to the
     * end); if they do not all fit, of as many as fit, and the range ends at the last one listed.
     */
    private DigestBuild buildDigest(SlotKey from, SlotKey last, boolean echo) {
        ByteWriter body = new ByteWriter(256);
        int[] count = {0};
        String[] previous = {null};
        SlotKey[] next = {null};
        SlotKey[] lastListed = {null};
        int budget = config.maxPayloadBytes() - 24 - 8 * (from.name().length() + (last == null ? 0 : last.name().length()));
        forEachWrittenSlot(from, (variable, index) -> {
            int slot = variable.slotOf(index);
            if (last != null && compare(variable.name, slot, last) > 0) {
                return false;
            }
            Stamp stamp = variable.stamps[index];
            if (stamp == Stamp.INITIAL) {
                return true;
            }
            SlotKey key = new SlotKey(variable.name, slot);
            int before = body.size();
            DsmMessages.writeVersion(body, new DsmMessages.Version(key, stamp), previous[0]);
            if (body.size() > budget) {
                body.truncate(before);
                next[0] = key;
                return false;
            }
            previous[0] = key.name();
            lastListed[0] = key;
            count[0]++;
            return true;
        });
        SlotKey to = next[0] != null ? lastListed[0] : last;
        if (next[0] != null && lastListed[0] == null) {
            // Not even one stamp fit (an absurdly long name): cover just the slot we stopped at.
            to = from;
        }
        ByteWriter payload = new ByteWriter(body.size() + 32);
        DsmMessages.writeDigestHeader(payload, echo, from, to, count[0]);
        payload.writeBytes(body.toByteArray());
        return new DigestBuild(payload.toByteArray(), next[0]);
    }

    private SlotKey firstKey() {
        if (variables.isEmpty()) {
            return null;
        }
        Variable<?> first = variables.firstEntry().getValue();
        return new SlotKey(first.name, first.slotOf(0));
    }

    @FunctionalInterface
    private interface SlotVisitor {
        /** Returns false to stop the walk. */
        boolean visit(Variable<?> variable, int index);
    }

    /**
     * Visits every slot that holds a write, at or after {@code from}, in key order, while the
     * visitor returns true. Slots at their initial value are skipped without a look: in a
     * large group most are, and a digest never lists them.
     */
    private void forEachWrittenSlot(SlotKey from, SlotVisitor visitor) {
        for (Variable<?> variable : variables.tailMap(from.name(), true).values()) {
            int start = variable.name.equals(from.name()) ? variable.firstIndexAtOrAfter(from.slot()) : 0;
            for (int index = variable.written.nextSetBit(start); index >= 0;
                 index = variable.written.nextSetBit(index + 1)) {
                if (!visitor.visit(variable, index)) {
                    return;
                }
            }
        }
    }

    /** The order of slot ({@code name}, {@code slot}) against {@code key}, as {@link SlotKey#compareTo}. */
    private static int compare(String name, int slot, SlotKey key) {
        int byName = name.compareTo(key.name());
        return byName != 0 ? byName : Integer.compare(slot, key.slot());
    }

    private record Undo(Object value, Stamp stamp) {
    }

    // ---- variables ----------------------------------------------------------------------

    /** A declared variable's local copies: one slot per robot (sw) or one slot (mw). */
    private abstract static class Variable<T> {
        final String name;
        final ValueType<T> type;
        final Object[] values;
        final Stamp[] stamps;
        /** The slots that hold a write (not the initial value): all that digests ever list. */
        final BitSet written = new BitSet();
        final long nameHash;

        Variable(String name, ValueType<T> type, Object initial, int slots) {
            this.name = name;
            this.nameHash = mix(name.hashCode());
            this.type = type;
            this.values = new Object[slots];
            this.stamps = new Stamp[slots];
            Arrays.fill(values, initial);
            Arrays.fill(stamps, Stamp.INITIAL);
        }

        void set(int index, Object value, Stamp stamp) {
            values[index] = value;
            stamps[index] = stamp;
            written.set(index, stamp != Stamp.INITIAL);
        }

        abstract int index(int slot);

        abstract int slotOf(int index);

        /** The first index whose slot is at or after {@code slot}. */
        abstract int firstIndexAtOrAfter(int slot);

        abstract boolean isValidStamp(int slot, Stamp stamp);
    }

    private final class SingleWriter<T> extends Variable<T> implements SwVariable<T> {
        SingleWriter(String name, ValueType<T> type, T initial) {
            super(name, type, initial, participants);
        }

        @Override
        int index(int slot) {
            return slot;
        }

        @Override
        int slotOf(int index) {
            return index;
        }

        @Override
        int firstIndexAtOrAfter(int slot) {
            return Math.max(0, slot);
        }

        @Override
        boolean isValidStamp(int slot, Stamp stamp) {
            return slot >= 0 && slot < participants && stamp.writer() == slot;
        }

        @Override
        public String name() {
            return name;
        }

        @Override
        @SuppressWarnings("unchecked")
        public T get(long slot) {
            return (T) values[checkedSlot(slot)];
        }

        @Override
        public void set(long slot, T value) {
            int index = checkedSlot(slot);
            if (index != selfId) {
                throw new StarlRuntimeError("robot " + selfId + " cannot write " + name + "[" + slot + "]: a sharedsw slot "
                        + "is written only by its owner, so this robot may write " + name + "[" + selfId + "] alone");
            }
            Object canonical = checkedValue(this, value);
            if (!canonical.equals(values[index])) {
                write(this, index, canonical, new Stamp(++lastVersion, selfId));
            }
        }

        @Override
        @SuppressWarnings("unchecked")
        public List<T> snapshot() {
            return (List<T>) Lists.of(values);
        }

        private int checkedSlot(long slot) {
            if (slot < 0 || slot >= participants) {
                throw new StarlRuntimeError(name + "[" + slot + "] does not exist: the robots are numbered 0.."
                        + (participants - 1));
            }
            return (int) slot;
        }
    }

    private final class MultiWriter<T> extends Variable<T> implements MwVariable<T> {
        MultiWriter(String name, ValueType<T> type, T initial) {
            super(name, type, initial, 1);
        }

        @Override
        int index(int slot) {
            return 0;
        }

        @Override
        int slotOf(int index) {
            return SlotKey.MULTI_WRITER;
        }

        @Override
        int firstIndexAtOrAfter(int slot) {
            return slot <= SlotKey.MULTI_WRITER ? 0 : 1;
        }

        @Override
        boolean isValidStamp(int slot, Stamp stamp) {
            return slot == SlotKey.MULTI_WRITER && stamp.writer() >= 0 && stamp.writer() < participants;
        }

        @Override
        public String name() {
            return name;
        }

        @Override
        @SuppressWarnings("unchecked")
        public T get() {
            return (T) values[0];
        }

        @Override
        public void set(T value) {
            // Always a new write, even of the value held: it must win over concurrent writes it follows.
            Object canonical = checkedValue(this, value);
            write(this, SlotKey.MULTI_WRITER, canonical, new Stamp(hlc.tick(clock.nowMicros() / 1000), selfId));
        }
    }
}
