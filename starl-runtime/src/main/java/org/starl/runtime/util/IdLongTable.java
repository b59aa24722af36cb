package org.starl.runtime.util;

import java.util.Arrays;

/**
 * A long for each of the participant ids put in it, kept in sorted arrays: sized by the ids
 * actually seen, not by the group. What a robot notes per peer (when it was last heard, the
 * barrier it reached) in a group of 10,000 costs memory only for the peers in radio range.
 * Positions (0 to {@link #size()} - 1) go in ascending id order. Not thread-safe.
 */
public final class IdLongTable {
    private final int maxIds;
    private int[] ids = new int[0];
    private long[] values = new long[0];
    private int size;

    /** A table of ids 0 to {@code maxIds} - 1: it never grows past that many. */
    public IdLongTable(int maxIds) {
        if (maxIds < 1) {
            throw new IllegalArgumentException("maxIds must be at least 1, was " + maxIds);
        }
        this.maxIds = maxIds;
    }

    /** How many ids hold a value. */
    public int size() {
        return size;
    }

    /** The id at {@code position}, in ascending order. */
    public int idAt(int position) {
        return ids[position];
    }

    /** The value at {@code position}. */
    public long valueAt(int position) {
        return values[position];
    }

    /** The value of {@code id}, or {@code absent} if it has none. */
    public long get(int id, long absent) {
        int position = Arrays.binarySearch(ids, 0, size, id);
        return position >= 0 ? values[position] : absent;
    }

    /** Sets the value of {@code id}, one of 0 to {@code maxIds} - 1. */
    public void put(int id, long value) {
        if (id < 0 || id >= maxIds) {
            throw new IllegalArgumentException("id must be in 0.." + (maxIds - 1) + ", was " + id);
        }
        int position = Arrays.binarySearch(ids, 0, size, id);
        if (position >= 0) {
            values[position] = value;
            return;
        }
        position = -position - 1;
        if (size == ids.length) {
            int capacity = Math.min(maxIds, Math.max(4, size + (size >> 1)));
            ids = Arrays.copyOf(ids, capacity);
            values = Arrays.copyOf(values, capacity);
        }
        System.arraycopy(ids, position, ids, position + 1, size - position);
        System.arraycopy(values, position, values, position + 1, size - position);
        ids[position] = id;
        values[position] = value;
        size++;
    }
}
