package org.starl.runtime.dsm;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collection;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.TreeSet;
import org.starl.runtime.codec.ByteWriter;
import org.starl.runtime.error.StarlRuntimeError;
import org.starl.runtime.time.Clock;
import org.starl.runtime.trace.TraceSink;

/**
 * One robot's copies of its group's shared variables, the rules of a local write, and the
 * merge rule: a received value replaces the local copy only if its stamp is higher, so
 * duplicates, delays and reordering change nothing. Keeps the replica's
 * {@linkplain DsmMessages.Summary summary} up to date with every change.
 */
final class Replica {
    private final int selfId;
    private final int participants;
    private final Clock clock;
    private final TraceSink trace;
    private final int maxPayloadBytes;
    private final PendingWrites pending;

    private final TreeMap<String, ReplicatedVariable<?>> variables = new TreeMap<>();
    private final HybridLogicalClock hlc = new HybridLogicalClock();
    private long lastVersion;
    /** The summary of this replica, kept up to date with every write: see {@link DsmMessages.Summary}. */
    private long writtenSlots;
    private long summaryHash;
    /** How many times a slot was set: what a digest built from the replica is current for. */
    private long changes;

    private long entriesApplied;
    private long entriesStale;
    private long entriesRejected;
    private long unknownVariables;

    /** The replica of robot {@code selfId}; local writes are noted in {@code pending}. */
    Replica(int selfId, int participants, Clock clock, TraceSink trace, DsmConfig config, PendingWrites pending) {
        this.selfId = selfId;
        this.participants = participants;
        this.clock = clock;
        this.trace = trace;
        this.maxPayloadBytes = config.maxPayloadBytes();
        this.pending = pending;
        this.lastVersion = config.versionEpoch() << 32;
    }

    <T> SwVariable<T> singleWriter(String name, ValueType<T> type, T initial) {
        SingleWriter<T> variable = new SingleWriter<>(name, type, type.canonical(initial));
        declare(variable);
        return variable;
    }

    <T> MwVariable<T> multiWriter(String name, ValueType<T> type, T initial) {
        MultiWriter<T> variable = new MultiWriter<>(name, type, type.canonical(initial));
        declare(variable);
        return variable;
    }

    private void declare(ReplicatedVariable<?> variable) {
        if (variables.putIfAbsent(variable.name, variable) != null) {
            throw new IllegalArgumentException("shared variable '" + variable.name + "' is declared twice");
        }
    }

    // ---- reading ------------------------------------------------------------------------

    /** The slot {@code key} of a declared variable, with its current value and stamp. */
    DsmMessages.Entry entryOf(SlotKey key) {
        return variables.get(key.name()).entry(key.slot());
    }

    /** The written slots of the variables {@code names} (undeclared ones skipped), in key order. */
    List<DsmMessages.Entry> writtenEntries(Collection<String> names) {
        List<DsmMessages.Entry> entries = new ArrayList<>();
        for (String name : new TreeSet<>(names)) {
            ReplicatedVariable<?> variable = variables.get(name);
            if (variable == null) {
                continue;
            }
            for (int position = 0; position < variable.size(); position++) {
                entries.add(new DsmMessages.Entry(new SlotKey(name, variable.slotAt(position)), variable.stampAt(position),
                        variable.valueAt(position)));
            }
        }
        return entries;
    }

    /**
     * True if any of {@code versions} is a valid stamp of a declared slot and newer than the one
     * held. A digest's versions come in runs of one name: its variable is looked up once a run.
     */
    boolean anyNewerThanHeld(List<DsmMessages.Version> versions) {
        String name = null;
        ReplicatedVariable<?> variable = null;
        for (DsmMessages.Version version : versions) {
            SlotKey key = version.key();
            if (!key.name().equals(name)) {
                name = key.name();
                variable = variables.get(name);
            }
            if (variable != null && variable.isValidStamp(key.slot(), version.stamp())
                    && version.stamp().isNewerThan(variable.stamp(key.slot()))) {
                return true;
            }
        }
        return false;
    }

    /** How many times a slot has been set (written, merged or restored) so far: while it stays the same, so does the replica. */
    long changes() {
        return changes;
    }

    /** This replica's summary: how many slots hold writes, and the XOR of their hashes. */
    DsmMessages.Summary summary() {
        return new DsmMessages.Summary(writtenSlots, summaryHash);
    }

    /** How many slots the replica holds in memory: those that hold a write. See {@link SharedMemory#slotsHeld()}. */
    int slotsHeld() {
        int held = 0;
        for (ReplicatedVariable<?> variable : variables.values()) {
            held += variable.size();
        }
        return held;
    }

    /** See {@link SharedMemory#view()}. */
    Map<String, Object> view() {
        Map<String, Object> view = new LinkedHashMap<>();
        for (ReplicatedVariable<?> variable : variables.values()) {
            if (variable instanceof MultiWriter) {
                view.put(variable.name, variable.value(SlotKey.MULTI_WRITER));
                continue;
            }
            Object[] slots = ((SingleWriter<?>) variable).allSlots();
            for (int slot = 0; slot < slots.length; slot++) {
                view.put(variable.name + "[" + slot + "]", slots[slot]);
            }
        }
        return view;
    }

    /** The first slot of all, or null if no variable is declared. */
    SlotKey firstKey() {
        if (variables.isEmpty()) {
            return null;
        }
        ReplicatedVariable<?> first = variables.firstEntry().getValue();
        return new SlotKey(first.name, first instanceof MultiWriter ? SlotKey.MULTI_WRITER : 0);
    }

    @FunctionalInterface
    interface SlotVisitor {
        /** Returns false to stop the walk. */
        boolean visit(ReplicatedVariable<?> variable, int position);
    }

    /**
     * Visits every slot that holds a write, at or after {@code from}, in key order, while the
     * visitor returns true. Slots at their initial value are not held, so never visited: in a
     * large group most are, and a digest never lists them.
     */
    void forEachWrittenSlot(SlotKey from, SlotVisitor visitor) {
        for (ReplicatedVariable<?> variable : variables.tailMap(from.name(), true).values()) {
            int start = variable.name.equals(from.name()) ? variable.firstPositionAtOrAfter(from.slot()) : 0;
            for (int position = start; position < variable.size(); position++) {
                if (!visitor.visit(variable, position)) {
                    return;
                }
            }
        }
    }

    // ---- merging ------------------------------------------------------------------------

    /** Merges one received entry: it replaces the local copy if its stamp is higher. */
    void merge(DsmMessages.Entry entry, long now) {
        ReplicatedVariable<?> variable = variables.get(entry.key().name());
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
        if (variable instanceof MultiWriter) {
            hlc.observe(entry.stamp().major());
        } else if (slot == selfId && entry.stamp().major() > lastVersion) {
            // Our own slot, written by an earlier life of this robot: continue above it.
            lastVersion = entry.stamp().major();
        }
        // One lookup of the slot for its stamp, its value and the write: at a thousand robots, the
        // three binary searches of each merge were some 7% of a patrol's samples.
        int position = variable.positionOf(slot);
        Stamp held = position >= 0 ? variable.stampAt(position) : Stamp.INITIAL;
        if (!entry.stamp().isNewerThan(held)) {
            entriesStale++;
            return;
        }
        boolean changed = !value.equals(position >= 0 ? variable.valueAt(position) : variable.initial);
        setSlotAt(variable, position, slot, value, entry.stamp());
        entriesApplied++;
        if (changed) {
            trace.shared(now, variable.name, slot, value);
        }
    }

    /** Puts back what a slot held before a failed effect wrote it. */
    void restore(DsmMessages.Entry before) {
        ReplicatedVariable<?> variable = variables.get(before.key().name());
        setSlot(variable, before.key().slot(), before.value(), before.stamp());
    }

    long entriesApplied() {
        return entriesApplied;
    }

    long entriesStale() {
        return entriesStale;
    }

    long entriesRejected() {
        return entriesRejected;
    }

    long unknownVariables() {
        return unknownVariables;
    }

    // ---- writing ------------------------------------------------------------------------

    private void write(ReplicatedVariable<?> variable, int slot, Object value, Stamp stamp) {
        pending.record(new SlotKey(variable.name, slot), variable.value(slot), variable.stamp(slot));
        setSlot(variable, slot, value, stamp);
    }

    private Object checkedValue(ReplicatedVariable<?> variable, Object value) {
        Object canonical = variable.type.canonical(value);
        if (!(canonical instanceof Long || canonical instanceof Double || canonical instanceof Boolean)) {
            ByteWriter probe = new ByteWriter(64);
            ValueCodec.write(probe, canonical);
            int limit = maxPayloadBytes - variable.name.length() - 32;
            if (probe.size() > limit) {
                throw new StarlRuntimeError("the value written to shared variable '" + variable.name + "' is too large to "
                        + "share: " + probe.size() + " bytes encoded, at most " + limit);
            }
        }
        return canonical;
    }

    private void setSlot(ReplicatedVariable<?> variable, int slot, Object value, Stamp stamp) {
        setSlotAt(variable, variable.positionOf(slot), slot, value, stamp);
    }

    /** {@link #setSlot} at {@code position}, what {@link ReplicatedVariable#positionOf} gave for the slot. */
    private void setSlotAt(ReplicatedVariable<?> variable, int position, int slot, Object value, Stamp stamp) {
        Stamp old = variable.putAt(position, slot, value, stamp);
        changes++;
        if (old != Stamp.INITIAL) {
            summaryHash ^= variable.hash(slot, old);
            writtenSlots--;
        }
        if (stamp != Stamp.INITIAL) {
            summaryHash ^= variable.hash(slot, stamp);
            writtenSlots++;
        }
    }

    // ---- the two kinds of variable ------------------------------------------------------

    private final class SingleWriter<T> extends ReplicatedVariable<T> implements SwVariable<T> {
        SingleWriter(String name, ValueType<T> type, T initial) {
            super(name, type, initial, participants);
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
            return (T) value(checkedSlot(slot));
        }

        @Override
        public void set(long slot, T value) {
            int index = checkedSlot(slot);
            if (index != selfId) {
                throw new StarlRuntimeError("robot " + selfId + " cannot write " + name + "[" + slot + "]: a sharedsw slot "
                        + "is written only by its owner, so this robot may write " + name + "[" + selfId + "] alone");
            }
            Object canonical = checkedValue(this, value);
            if (!canonical.equals(value(index))) {
                write(this, index, canonical, new Stamp(++lastVersion, selfId));
            }
        }

        @Override
        @SuppressWarnings("unchecked")
        public List<T> snapshot() {
            return (List<T>) Collections.unmodifiableList(Arrays.asList(allSlots()));
        }

        /** Every slot's value, by owner: the initial value where none is held. */
        Object[] allSlots() {
            Object[] all = new Object[participants];
            Arrays.fill(all, initial);
            for (int position = 0; position < size(); position++) {
                all[slotAt(position)] = valueAt(position);
            }
            return all;
        }

        private int checkedSlot(long slot) {
            if (slot < 0 || slot >= participants) {
                throw new StarlRuntimeError(name + "[" + slot + "] does not exist: the robots are numbered 0.."
                        + (participants - 1));
            }
            return (int) slot;
        }
    }

    private final class MultiWriter<T> extends ReplicatedVariable<T> implements MwVariable<T> {
        MultiWriter(String name, ValueType<T> type, T initial) {
            super(name, type, initial, 1);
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
            return (T) value(SlotKey.MULTI_WRITER);
        }

        @Override
        public void set(T value) {
            // Always a new write, even of the value held: it must win over concurrent writes it follows.
            Object canonical = checkedValue(this, value);
            write(this, SlotKey.MULTI_WRITER, canonical, new Stamp(hlc.tick(clock.nowMicros() / 1000), selfId));
        }
    }
}
