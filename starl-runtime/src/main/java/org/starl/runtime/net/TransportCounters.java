package org.starl.runtime.net;

import java.util.concurrent.atomic.AtomicLong;

/** The counters behind {@link TransportStats}, safe to bump from a transport's own threads. */
final class TransportCounters {
    private final AtomicLong sent = new AtomicLong();
    private final AtomicLong received = new AtomicLong();
    private final AtomicLong dropped = new AtomicLong();

    void sent() {
        sent.incrementAndGet();
    }

    void received() {
        received.incrementAndGet();
    }

    void dropped() {
        dropped.incrementAndGet();
    }

    void dropped(long count) {
        dropped.addAndGet(count);
    }

    TransportStats snapshot() {
        return new TransportStats(sent.get(), received.get(), dropped.get());
    }
}
