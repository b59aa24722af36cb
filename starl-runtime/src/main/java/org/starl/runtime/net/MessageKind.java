package org.starl.runtime.net;

/** What a message's payload is, as the byte {@code type} of the frame. Codes are part of the wire format. */
public enum MessageKind {
    /** Shared-memory writes: one effect's writes, or entries a peer lacked. */
    DSM_UPDATE(1),
    /** Shared-memory anti-entropy: the versions the sender holds for a range of keys. */
    DSM_DIGEST(2),
    /** Failure detection: "I am alive", broadcast every heartbeat period. */
    HEARTBEAT(3),
    /** Barriers: the highest barrier the sender has reached. */
    BARRIER_STATE(4),
    /** Atomic blocks: a request for a block's lock, to the lock manager (the leader). */
    LOCK_REQUEST(5),
    /** Atomic blocks: the manager grants a lock, with the shared writes made under it. */
    LOCK_GRANT(6),
    /** Atomic blocks: the holder releases a lock, with the shared writes its effect made. */
    LOCK_RELEASE(7),
    /** Set consensus: a robot's proposal for a key, to the leader. */
    CONSENSUS_PROPOSE(8),
    /** Set consensus: the leader asks everyone to accept its value for a key. */
    CONSENSUS_ACCEPT(9),
    /** Set consensus: the sender has accepted the value for a key. */
    CONSENSUS_ACK(10),
    /** Set consensus: the value decided for a key. */
    CONSENSUS_DECIDE(11);

    /** Kinds by code, built once: every received frame looks its kind up, and values() copies. */
    private static final MessageKind[] BY_CODE = byCode();

    private final int code;

    MessageKind(int code) {
        this.code = code;
    }

    /** The byte on the wire. */
    public int code() {
        return code;
    }

    /** The kind with wire code {@code code}, or null if there is none. */
    public static MessageKind fromCode(int code) {
        return code >= 0 && code < BY_CODE.length ? BY_CODE[code] : null;
    }

    private static MessageKind[] byCode() {
        int largest = 0;
        for (MessageKind kind : values()) {
            largest = Math.max(largest, kind.code);
        }
        MessageKind[] table = new MessageKind[largest + 1];
        for (MessageKind kind : values()) {
            table[kind.code] = kind;
        }
        return table;
    }
}
