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
 * only, and forgets on a collision, which costs a recomputation, never a wrong answer. Not thread-safe: the
 * simulator runs every robot on one thread.
 */
public final class TagMemo {
    private static final int SLOTS = 1 << 10;

    private final GroupKey key;
    private final byte[][] datagrams = new byte[SLOTS][];
    private final int[] lengths = new int[SLOTS];

    /** A memo for codecs holding {@code key} (that very object). */
    public TagMemo(GroupKey key) {
        this.key = Objects.requireNonNull(key, "key");
    }

    /** The key the remembered tags were verified under. */
    GroupKey key() {
        return key;
    }

    /** True if the first {@code length} bytes of this very array were verified. */
    boolean verified(byte[] datagram, int length) {
        int slot = slot(datagram, length);
        return datagrams[slot] == datagram && lengths[slot] == length;
    }

    /** Remembers that the first {@code length} bytes of {@code datagram} carry a valid tag. */
    void remember(byte[] datagram, int length) {
        int slot = slot(datagram, length);
        datagrams[slot] = datagram;
        lengths[slot] = length;
    }

    /** The slot of a datagram of at least four bytes: from its tag's last bytes, which are as good as random. */
    private static int slot(byte[] datagram, int length) {
        return ((datagram[length - 1] & 0xFF) | (datagram[length - 2] & 0xFF) << 8) & (SLOTS - 1);
    }
}
