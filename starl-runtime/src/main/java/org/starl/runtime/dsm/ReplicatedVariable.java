package org.starl.runtime.dsm;

import java.util.Arrays;
import java.util.BitSet;

/**
 * A declared shared variable's local copies in one replica: one slot per robot
 * ({@code sharedsw}) or one slot ({@code sharedmw}), each a value with its stamp.
 */
abstract class ReplicatedVariable<T> {
    final String name;
    final ValueType<T> type;
    final Object[] values;
    final Stamp[] stamps;
    /** The slots that hold a write (not the initial value): all that digests ever list. */
    final BitSet written = new BitSet();
    private final long nameHash;

    ReplicatedVariable(String name, ValueType<T> type, Object initial, int slots) {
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

    /** The slot at {@code index} with its value and stamp. */
    DsmMessages.Entry entry(int index) {
        return new DsmMessages.Entry(new SlotKey(name, slotOf(index)), stamps[index], values[index]);
    }

    /** A well-mixed 64-bit hash of (name, slot, stamp), the same on every robot. */
    long hash(int index, Stamp stamp) {
        long h = nameHash;
        h = mix(h ^ slotOf(index));
        h = mix(h ^ stamp.major());
        return mix(h ^ stamp.writer());
    }

    abstract int index(int slot);

    abstract int slotOf(int index);

    /** The first index whose slot is at or after {@code slot}. */
    abstract int firstIndexAtOrAfter(int slot);

    abstract boolean isValidStamp(int slot, Stamp stamp);

    private static long mix(long z) {
        z = (z ^ (z >>> 30)) * 0xbf58476d1ce4e5b9L;
        z = (z ^ (z >>> 27)) * 0x94d049bb133111ebL;
        return z ^ (z >>> 31);
    }
}
