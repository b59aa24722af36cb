package org.starl.runtime.net;

import java.util.Collections;
import java.util.EnumMap;
import java.util.Map;
import java.util.Objects;

/**
 * Counters of a {@link Messenger} since it was created. Every datagram the transport handed
 * it is counted exactly once: accepted (a handler took it), unhandled (authentic but no
 * handler subscribed for its kind) or rejected for one reason.
 *
 * @param sent      messages encoded and handed to the transport (a broadcast counts once)
 * @param accepted  messages a handler processed without throwing
 * @param unhandled authentic messages of a kind nobody subscribed to
 * @param rejected  rejected datagrams per reason, every reason present, in enum order
 * @param transport the transport's own counters at the same moment
 */
public record MessengerStats(long sent, long accepted, long unhandled, Map<RejectReason, Long> rejected,
                             TransportStats transport) {

    /** Copies {@code rejected}, filling absent reasons with 0. */
    public MessengerStats {
        Objects.requireNonNull(rejected, "rejected");
        Objects.requireNonNull(transport, "transport");
        EnumMap<RejectReason, Long> copy = new EnumMap<>(RejectReason.class);
        for (RejectReason reason : RejectReason.values()) {
            copy.put(reason, rejected.getOrDefault(reason, 0L));
        }
        rejected = Collections.unmodifiableMap(copy);
    }

    /** Datagrams rejected for {@code reason}. */
    public long rejected(RejectReason reason) {
        return rejected.get(reason);
    }

    /** Datagrams rejected for any reason. */
    public long rejectedTotal() {
        long total = 0;
        for (long count : rejected.values()) {
            total += count;
        }
        return total;
    }

    /** Every datagram this messenger was handed: accepted + unhandled + rejected. */
    public long received() {
        return accepted + unhandled + rejectedTotal();
    }
}
