package org.starl.runtime.net;

import java.util.Objects;

/**
 * Datagrams whose tag is known to be valid, shared by the codecs of one process that hold the
 * same key: the frames they sent (a codec computed the tag itself) and the datagrams they
 * verified. The simulator hands one broadcast's bytes to every robot, and each would otherwise
 * recompute the HMAC-SHA256 its sender computed already. A datagram is known by its bytes (the
 * very array, or a copy): the same bytes under the same key verify the same way, so what a
 * robot accepts or rejects is unchanged, only done once, and comparing some hundred bytes
 * costs far less than a tag. A codec remembers a copy of what it sends, and the array it was
 * handed of what it verified, which the simulator's radio never changes after delivery.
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

    /**
     * True if the first {@code length} bytes of {@code datagram} are known to carry a valid tag.
     * Found by its bytes, the array itself is remembered in place of the copy it matched: the
     * simulator hands one broadcast's array to all its recipients, so the next ones find it at
     * once instead of comparing the bytes again (at 1,000 robots, 999 times a broadcast). So
     * {@code datagram} must not change after this call, as {@link #remember} asks.
     */
    boolean verified(byte[] datagram, int length) {
        int slot = slot(datagram, length);
        Verified entry = slots[slot];
        if (entry == null || entry.length() != length) {
            return false;
        }
        if (entry.datagram() == datagram) {
            return true;
        }
        if (!sameBytes(entry.datagram(), datagram, length)) {
            return false;
        }
        slots[slot] = new Verified(datagram, length);
        return true;
    }

    /**
     * Remembers that the first {@code length} bytes of {@code datagram} carry a valid tag; the
     * array must not change from now on (a codec remembers a copy of what it sends).
     */
    void remember(byte[] datagram, int length) {
        slots[slot(datagram, length)] = new Verified(datagram, length);
    }

    private static boolean sameBytes(byte[] a, byte[] b, int length) {
        // From the end: the tag is where two datagrams differ first.
        for (int i = length - 1; i >= 0; i--) {
            if (a[i] != b[i]) {
                return false;
            }
        }
        return true;
    }

    /** The slot of a datagram of at least four bytes: from its tag's last bytes, which are as good as random. */
    private int slot(byte[] datagram, int length) {
        return ((datagram[length - 1] & 0xFF) | (datagram[length - 2] & 0xFF) << 8) & (slots.length - 1);
    }
}
