package org.starl.runtime.dsm;

/**
 * One replicated slot: a variable name and, for {@code sharedsw}, the owner's id; {@code -1}
 * for a {@code sharedmw} variable. Ordered by name, then slot: the order of digests.
 */
record SlotKey(String name, int slot) implements Comparable<SlotKey> {

    /** The owner of a {@code sharedmw} variable's one slot. */
    static final int MULTI_WRITER = -1;

    @Override
    public int compareTo(SlotKey other) {
        int byName = name.compareTo(other.name);
        return byName != 0 ? byName : Integer.compare(slot, other.slot);
    }
}
