package org.starl.runtime.util;

import java.util.Arrays;

/**
 * An object for each of the participant ids put in it, kept in sorted arrays: sized by the
 * ids actually seen, not by the group (a frame codec's replay window per sender, say). Not
 * thread-safe.
 *
 * @param <V> the values
 */
public final class IdTable<V> {
    private final int maxIds;
    private int[] ids = new int[0];
    private Object[] values = new Object[0];
    private int size;

    /** A table of ids 0 to {@code maxIds} - 1: it never grows past that many. */
    public IdTable(int maxIds) {
        if (maxIds < 1) {
            throw new IllegalArgumentException("maxIds must be at least 1, was " + maxIds);
        }
        this.maxIds = maxIds;
    }

    /** How many ids hold a value. */
    public int size() {
        return size;
    }

    /** The value of {@code id}, or null if it has none. */
    @SuppressWarnings("unchecked")
    public V get(int id) {
        int position = Arrays.binarySearch(ids, 0, size, id);
        return position >= 0 ? (V) values[position] : null;
    }

    /** Sets the value of {@code id}, one of 0 to {@code maxIds} - 1. */
    public void put(int id, V value) {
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
