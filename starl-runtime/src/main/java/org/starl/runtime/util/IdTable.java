package org.starl.runtime.util;

import java.util.Arrays;

/**
 * An object for each of the participant ids put in it, sized by the ids actually seen, not by
 * the group (a frame codec's replay window per sender, say). Not thread-safe.
 *
 * <p>Two forms, each where it costs the less memory: sorted arrays of the ids and their
 * values while the ids are few and far between (a robot of 10,000 that hears a few dozen), and
 * an array by id once at least half the ids up to the highest hold a value (a group of 1,000
 * that all hear each other). The sorted arrays take a binary search for each lookup and a
 * shift for each new id: in a patrol of 1,000 Creates with an unlimited radio, where each
 * robot hears every other, the replay windows' searches and shifts were a tenth of the
 * profile's samples.
 *
 * @param <V> the values
 */
public final class IdTable<V> {
    private final int maxIds;
    /** Sorted: the ids that hold a value, at {@code 0} to {@code size - 1}; unused once by id. */
    private int[] ids = new int[0];
    /** Sorted: the values of {@link #ids}, position for position. By id: each id's value, or null. */
    private Object[] values = new Object[0];
    private boolean byId;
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
        if (byId) {
            return id >= 0 && id < values.length ? (V) values[id] : null;
        }
        int position = Arrays.binarySearch(ids, 0, size, id);
        return position >= 0 ? (V) values[position] : null;
    }

    /** Sets the value of {@code id}, one of 0 to {@code maxIds} - 1, to {@code value}, not null. */
    public void put(int id, V value) {
        if (id < 0 || id >= maxIds) {
            throw new IllegalArgumentException("id must be in 0.." + (maxIds - 1) + ", was " + id);
        }
        if (value == null) {
            throw new IllegalArgumentException("a value is not null");
        }
        if (byId) {
            if (id < values.length) {
                if (values[id] == null) {
                    size++;
                }
                values[id] = value;
                return;
            }
            if (!halfFull(size + 1, id)) {
                toSorted();
            } else {
                int length = Math.min(maxIds, Math.max(id + 1, values.length + (values.length >> 1)));
                values = Arrays.copyOf(values, length);
                values[id] = value;
                size++;
                return;
            }
        }
        putSorted(id, value);
        if (halfFull(size, ids[size - 1])) {
            toById();
        }
    }

    /** True if {@code count} ids are half or more of those up to {@code highestId}: an array by id costs no more. */
    private static boolean halfFull(int count, int highestId) {
        return 2L * count >= highestId + 1L;
    }

    private void putSorted(int id, Object value) {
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

    private void toById() {
        Object[] byIdValues = new Object[ids[size - 1] + 1];
        for (int position = 0; position < size; position++) {
            byIdValues[ids[position]] = values[position];
        }
        values = byIdValues;
        ids = new int[0];
        byId = true;
    }

    private void toSorted() {
        int[] sortedIds = new int[size + 1];
        Object[] sortedValues = new Object[size + 1];
        int position = 0;
        for (int id = 0; id < values.length; id++) {
            if (values[id] != null) {
                sortedIds[position] = id;
                sortedValues[position++] = values[id];
            }
        }
        ids = sortedIds;
        values = sortedValues;
        byId = false;
    }
}
