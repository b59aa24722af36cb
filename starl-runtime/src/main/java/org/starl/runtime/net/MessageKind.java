package org.starl.runtime.net;

/** What a message's payload is, as the byte {@code type} of the frame. Codes are part of the wire format. */
public enum MessageKind {
    /** Shared-memory writes: one effect's writes, or entries a peer lacked. */
    DSM_UPDATE(1),
    /** Shared-memory anti-entropy: the versions the sender holds for a range of keys. */
    DSM_DIGEST(2);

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
        for (MessageKind kind : values()) {
            if (kind.code == code) {
                return kind;
            }
        }
        return null;
    }
}
