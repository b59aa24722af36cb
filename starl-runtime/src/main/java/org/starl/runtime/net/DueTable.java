package org.starl.runtime.net;

/**
 * A bucket for each pending due time (µs): what one clock's deliveries are grouped by. A hash
 * table on the due times themselves, open addressing with linear probing, the keys in one
 * array and the buckets in another; a removal shifts the entries after it back, so no marks of
 * removed entries pile up.
 *
 * <p>Why not a {@code HashMap<Long, B>}: at a thousand robots every broadcast puts a delivery
 * in each of 999 recipients' tables, and there the hash map's lookups (its table, its entry
 * and the boxed key, each a cache miss in a different robot's memory, and a {@code Long} made
 * for every lookup) were a sixth of a patrol's samples. Here a lookup reads one slot of each
 * array.
 */
final class DueTable<B> {
    private static final int FIRST_SLOTS = 16;
    /** Fibonacci hashing: spreads due times that differ in their low digits only. */
    private static final long SPREAD = 0x9E3779B97F4A7C15L;

    private long[] dueMicros = new long[FIRST_SLOTS];
    private Object[] buckets = new Object[FIRST_SLOTS];
    private int shift = Long.SIZE - Integer.numberOfTrailingZeros(FIRST_SLOTS);
    private int size;

    /** The bucket of {@code due}, or null if none is pending. */
    @SuppressWarnings("unchecked")
    B get(long due) {
        int mask = buckets.length - 1;
        for (int slot = home(due); buckets[slot] != null; slot = (slot + 1) & mask) {
            if (dueMicros[slot] == due) {
                return (B) buckets[slot];
            }
        }
        return null;
    }

    /** Adds {@code bucket} (not null) as that of {@code due}, which has none. */
    void put(long due, B bucket) {
        if (bucket == null) {
            throw new IllegalArgumentException("a bucket is not null");
        }
        if (2 * (size + 1) > buckets.length) {
            grow();
        }
        place(due, bucket);
        size++;
    }

    /** Removes and returns the bucket of {@code due}, or null if none is pending. */
    @SuppressWarnings("unchecked")
    B remove(long due) {
        int mask = buckets.length - 1;
        int slot = home(due);
        while (buckets[slot] != null && dueMicros[slot] != due) {
            slot = (slot + 1) & mask;
        }
        if (buckets[slot] == null) {
            return null;
        }
        B removed = (B) buckets[slot];
        // Shift back every entry of the run after it whose home is not between the gap and it.
        int gap = slot;
        for (int next = (gap + 1) & mask; buckets[next] != null; next = (next + 1) & mask) {
            int home = home(dueMicros[next]);
            if (((next - home) & mask) >= ((next - gap) & mask)) {
                buckets[gap] = buckets[next];
                dueMicros[gap] = dueMicros[next];
                gap = next;
            }
        }
        buckets[gap] = null;
        size--;
        return removed;
    }

    /** How many due times are pending. */
    int size() {
        return size;
    }

    private void place(long due, Object bucket) {
        int mask = buckets.length - 1;
        int slot = home(due);
        while (buckets[slot] != null) {
            slot = (slot + 1) & mask;
        }
        buckets[slot] = bucket;
        dueMicros[slot] = due;
    }

    private void grow() {
        long[] oldDue = dueMicros;
        Object[] oldBuckets = buckets;
        dueMicros = new long[oldBuckets.length * 2];
        buckets = new Object[oldBuckets.length * 2];
        shift--;
        for (int slot = 0; slot < oldBuckets.length; slot++) {
            if (oldBuckets[slot] != null) {
                place(oldDue[slot], oldBuckets[slot]);
            }
        }
    }

    private int home(long due) {
        return (int) ((due * SPREAD) >>> shift);
    }
}
