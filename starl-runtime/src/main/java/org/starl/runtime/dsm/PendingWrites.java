package org.starl.runtime.dsm;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;

/**
 * The slots written by the effect now running, each with what it held before the effect's
 * first write to it: at the end of the effect they are either sent, together, or undone.
 */
final class PendingWrites {
    private final TreeMap<SlotKey, DsmMessages.Entry> before = new TreeMap<>();

    /** Notes a write to {@code key}, which held {@code value} under {@code stamp}; a later write keeps the first note. */
    void record(SlotKey key, Object value, Stamp stamp) {
        before.putIfAbsent(key, new DsmMessages.Entry(key, stamp, value));
    }

    /** True if the effect has written nothing. */
    boolean isEmpty() {
        return before.isEmpty();
    }

    /** The slots written, in key order, and forgets them: the effect's writes stand. */
    List<SlotKey> takeWritten() {
        List<SlotKey> written = new ArrayList<>(before.keySet());
        before.clear();
        return written;
    }

    /** What the written slots held before the effect, in key order, and forgets them: the writes are to be undone. */
    List<DsmMessages.Entry> takeUndo() {
        List<DsmMessages.Entry> undo = new ArrayList<>(before.size());
        for (Map.Entry<SlotKey, DsmMessages.Entry> write : before.entrySet()) {
            undo.add(write.getValue());
        }
        before.clear();
        return undo;
    }
}
