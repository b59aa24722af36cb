package org.starl.runtime.net;

import java.util.EnumMap;
import java.util.Map;
import java.util.Objects;

/** What {@link FrameCodec#decode} made of a datagram: an accepted frame or the reason it was rejected. */
public sealed interface DecodeResult permits DecodeResult.Accepted, DecodeResult.Rejected {

    /** An authentic, fresh, well-formed frame. */
    record Accepted(Frame frame) implements DecodeResult {
        /** Checks the frame is present. */
        public Accepted {
            Objects.requireNonNull(frame, "frame");
        }
    }

    /** A datagram that must be ignored, and why. */
    record Rejected(RejectReason reason) implements DecodeResult {
        private static final Map<RejectReason, Rejected> CACHE = new EnumMap<>(RejectReason.class);

        static {
            for (RejectReason reason : RejectReason.values()) {
                CACHE.put(reason, new Rejected(reason));
            }
        }

        /** Checks the reason is present. */
        public Rejected {
            Objects.requireNonNull(reason, "reason");
        }

        /** The shared instance for {@code reason}: rejecting a flood of junk allocates nothing. */
        public static Rejected of(RejectReason reason) {
            return CACHE.get(Objects.requireNonNull(reason, "reason"));
        }
    }
}
