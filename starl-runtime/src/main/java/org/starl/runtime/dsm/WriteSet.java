package org.starl.runtime.dsm;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;

/**
 * The shared writes of one effect, as the update payloads the shared memory broadcast for
 * them ({@link SharedMemory#publishPending()}). An atomic block's lock hands them on: the
 * release carries them to every robot, and a later grant carries the manager's copy of the
 * variables written under the lock, both merged with {@link SharedMemory#mergeUpdates}.
 * Immutable.
 */
public final class WriteSet {
    /** No writes: what an effect that wrote nothing, or failed, hands on. */
    public static final WriteSet NONE = new WriteSet(Collections.<byte[]>emptyList());

    private final List<byte[]> payloads;

    private WriteSet(List<byte[]> payloads) {
        this.payloads = payloads;
    }

    /**
     * The writes carried by {@code payloads}, in this order: update payloads as the shared
     * memory encodes them (a lock message carries them as they are). The list is copied.
     */
    public static WriteSet of(List<byte[]> payloads) {
        return payloads.isEmpty() ? NONE : new WriteSet(Collections.unmodifiableList(new ArrayList<>(payloads)));
    }

    /** The update payloads, in the order they were sent. Unmodifiable. */
    public List<byte[]> payloads() {
        return payloads;
    }

    /** True if there are no writes. */
    public boolean isEmpty() {
        return payloads.isEmpty();
    }
}
