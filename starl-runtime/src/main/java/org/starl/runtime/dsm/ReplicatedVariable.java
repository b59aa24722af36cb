package org.starl.runtime.dsm;

import java.util.Arrays;

/**
 * A declared shared variable's local copies in one replica, kept sparse: only the slots that
 * hold a write, each a value with its stamp, in sorted arrays by slot (for {@code sharedsw} the
 * owner's id, for {@code sharedmw} its one slot {@link SlotKey#MULTI_WRITER}). A slot not held
 * is at the initial value under {@link Stamp#INITIAL}, so a replica of a group of n robots
 * of which k wrote keeps k slots, not n. A position (0 to {@link #size()} - 1) names a held
 * slot in ascending slot order, the order of digests; positions move when a slot is added
 * or dropped.
 */
abstract class ReplicatedVariable<T> {
    private static final int[] NO_SLOTS = {};
    private static final Object[] NO_VALUES = {};
    private static final Stamp[] NO_STAMPS = {};

    final String name;
    final ValueType<T> type;
    /** The value of every slot not held. */
    final Object initial;
    private final long nameHash;
    /** How many slots there can be: the arrays never grow past it, so a variable every robot wrote costs little more than one slot per robot. */
    private final int maxSlots;

    private int[] slots = NO_SLOTS;
    private Object[] values = NO_VALUES;
    private Stamp[] stamps = NO_STAMPS;
    private int size;

    ReplicatedVariable(String name, ValueType<T> type, Object initial, int maxSlots) {
        this.name = name;
        this.maxSlots = maxSlots;
        this.nameHash = mix(name.hashCode());
        this.type = type;
        this.initial = initial;
    }

    /** How many slots hold a write: all this variable keeps in memory, and all that digests ever list. */
    int size() {
        return size;
    }

    /** The slot held at {@code position}. */
    int slotAt(int position) {
        return slots[position];
    }

    Object valueAt(int position) {
        return values[position];
    }

    Stamp stampAt(int position) {
        return stamps[position];
    }

    /** The value of {@code slot}: the one held, or the initial value. */
    Object value(int slot) {
        int position = positionOf(slot);
        return position >= 0 ? values[position] : initial;
    }

    /** The stamp of {@code slot}: the one held, or {@link Stamp#INITIAL}. */
    Stamp stamp(int slot) {
        int position = positionOf(slot);
        return position >= 0 ? stamps[position] : Stamp.INITIAL;
    }

    /**
     * Sets {@code slot}, at {@code position} (what {@link #positionOf} gave for it since the last
     * change: a merge that has looked the slot up does not look it up again), and returns the
     * stamp it had; under {@link Stamp#INITIAL} (an undone first write) the slot is dropped, back
     * at its initial value.
     */
    Stamp putAt(int position, int slot, Object value, Stamp stamp) {
        if (position >= 0) {
            Stamp old = stamps[position];
            if (stamp == Stamp.INITIAL) {
                remove(position);
            } else {
                values[position] = value;
                stamps[position] = stamp;
            }
            return old;
        }
        if (stamp != Stamp.INITIAL) {
            insert(-position - 1, slot, value, stamp);
        }
        return Stamp.INITIAL;
    }

    /** The first position whose slot is at or after {@code slot} ({@link #size()} if none). */
    int firstPositionAtOrAfter(int slot) {
        int position = positionOf(slot);
        return position >= 0 ? position : -position - 1;
    }

    /** The slot {@code slot} with its value and stamp. */
    DsmMessages.Entry entry(int slot) {
        int position = positionOf(slot);
        return position >= 0
                ? new DsmMessages.Entry(new SlotKey(name, slot), stamps[position], values[position])
                : new DsmMessages.Entry(new SlotKey(name, slot), Stamp.INITIAL, initial);
    }

    /** A well-mixed 64-bit hash of (name, slot, stamp), the same on every robot. */
    long hash(int slot, Stamp stamp) {
        long h = nameHash;
        h = mix(h ^ slot);
        h = mix(h ^ stamp.major());
        return mix(h ^ stamp.writer());
    }

    abstract boolean isValidStamp(int slot, Stamp stamp);

    /**
     * The position of {@code slot}, or (-(insertion point) - 1) if it is not held: for
     * {@link #valueAt}, {@link #stampAt} and {@link #putAt}.
     */
    int positionOf(int slot) {
        return Arrays.binarySearch(slots, 0, size, slot);
    }

    private void insert(int position, int slot, Object value, Stamp stamp) {
        if (size == slots.length) {
            int capacity = Math.min(maxSlots, Math.max(4, size + (size >> 1)));
            slots = Arrays.copyOf(slots, capacity);
            values = Arrays.copyOf(values, capacity);
            stamps = Arrays.copyOf(stamps, capacity);
        }
        int moved = size - position;
        System.arraycopy(slots, position, slots, position + 1, moved);
        System.arraycopy(values, position, values, position + 1, moved);
        System.arraycopy(stamps, position, stamps, position + 1, moved);
        slots[position] = slot;
        values[position] = value;
        stamps[position] = stamp;
        size++;
    }

    private void remove(int position) {
        int moved = size - position - 1;
        System.arraycopy(slots, position + 1, slots, position, moved);
        System.arraycopy(values, position + 1, values, position, moved);
        System.arraycopy(stamps, position + 1, stamps, position, moved);
        size--;
        values[size] = null;
        stamps[size] = null;
    }

    private static long mix(long z) {
        z = (z ^ (z >>> 30)) * 0xbf58476d1ce4e5b9L;
        z = (z ^ (z >>> 27)) * 0x94d049bb133111ebL;
        return z ^ (z >>> 31);
    }
}
