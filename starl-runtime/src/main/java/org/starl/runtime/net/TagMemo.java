package org.starl.runtime.net;

import java.util.Objects;

/**
 * Datagrams whose tag a {@link FrameCodec} has already verified, shared by the codecs of one
 * process that hold the same key: the simulator hands one broadcast's bytes to every robot,
 * and each would recompute the same HMAC-SHA256. The memo is keyed by the array itself (its
 * identity, and the length checked): the same bytes under the same key verify the same way,
 * so what a robot accepts or rejects is unchanged, only done once. It relies on a datagram not
 * being changed after it is sent, as the simulator's radio guarantees.
 *
 * <p>Direct-mapped (by the tag's last bytes) and small: it remembers the recent datagrams
 * only, and forgets on a collision, which costs a recomputation, never a wrong answer.
 *
 * <p>Safe to share between threads (the simulator runs robots side by side): each slot is one
 * reference to an immutable entry, so a reader sees a whole entry or another, and one it does
 * not see yet only costs a recomputation.
 */
public final class TagMemo {
    private static final int SMALLEST = 1 << 10;
    /** The tag's last two bytes pick the slot: more slots than that could not be told apart. */
    private static final int LARGEST = 1 << 16;

    private final GroupKey key;
    private final Verified[] slots;

    /** The first {@code length} bytes of {@code datagram} carry a valid tag. */
    private record Verified(byte[] datagram, int length) {
    }

    /** A memo for codecs holding {@code key} (that very object), of 1,024 slots. */
    public TagMemo(GroupKey key) {
        this(key, SMALLEST);
    }

    /**
     * A memo for codecs holding {@code key}, of enough slots (1,024 to 65,536) for about
     * {@code datagramsInFlight} datagrams at once: a team of thousands has that many broadcasts
     * on their way within a delivery's jitter, and a smaller memo would forget them before the
     * last recipient looks.
     */
    public TagMemo(GroupKey key, int datagramsInFlight) {
        this.key = Objects.requireNonNull(key, "key");
        int size = SMALLEST;
        while (size < LARGEST && size < 2L * datagramsInFlight) {
            size *= 2;
        }
        this.slots = new Verified[size];
    }

    /** The key the remembered tags were verified under. */
    GroupKey key() {
        return key;
    }

    /** True if the first {@code length} bytes of this very array were verified. */
    boolean verified(byte[] datagram, int length) {
        Verified entry = slots[slot(datagram, length)];
        return entry != null && entry.datagram() == datagram && entry.length() == length;
    }

    /** Remembers that the first {@code length} bytes of {@code datagram} carry a valid tag. */
    void remember(byte[] datagram, int length) {
        slots[slot(datagram, length)] = new Verified(datagram, length);
    }

    /** The slot of a datagram of at least four bytes: from its tag's last bytes, which are as good as random. */
    private int slot(byte[] datagram, int length) {
        return ((datagram[length - 1] & 0xFF) | (datagram[length - 2] & 0xFF) << 8) & (slots.length - 1);
    }
}
