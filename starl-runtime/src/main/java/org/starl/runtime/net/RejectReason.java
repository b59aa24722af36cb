package org.starl.runtime.net;

/** Why a received datagram was not handed to a message handler. */
public enum RejectReason {
    /** Shorter than a header and a tag, or than the payload length it declares. */
    TRUNCATED,
    /** Does not start with the magic bytes {@code "SL"}: not a StarL frame at all. */
    BAD_MAGIC,
    /** A frame of a wire-format version this runtime does not speak. */
    UNSUPPORTED_VERSION,
    /** A frame of another robot group sharing the network. */
    WRONG_GROUP,
    /** The declared payload length disagrees with the datagram's size, or exceeds the maximum. */
    BAD_LENGTH,
    /** A message kind code this runtime does not know (a peer running a newer version). */
    UNKNOWN_KIND,
    /** Sent by this robot itself: its own broadcast looped back by multicast. */
    FROM_SELF,
    /** The authentication tag does not match: a wrong group key, corruption or forgery. */
    BAD_TAG,
    /** Authentic, but its sequence number was already accepted or is too old to tell. */
    REPLAYED,
    /**
     * Authentic and fresh, but its handler failed on the payload. Never produced by
     * {@link FrameCodec}; {@link Messenger} counts it when a handler throws.
     */
    MALFORMED_PAYLOAD
}
