package org.starl.runtime.coord;

import java.util.LinkedHashSet;
import java.util.Map;
import java.util.TreeMap;
import org.starl.runtime.dsm.SharedMemory;
import org.starl.runtime.dsm.WriteSet;
import org.starl.runtime.net.MessageChannel;
import org.starl.runtime.net.MessageKind;
import org.starl.runtime.time.Clock;

/**
 * A robot's own side of the locks of atomic blocks: it requests a lock from the manager
 * (again every retry period until granted), uses a grant only while less than a lease has
 * passed since the request it echoes was sent, and broadcasts its release with the writes
 * made under the lock. See {@link LockService}.
 */
final class LockClient {
    private static final int REMEMBERED_TOKENS = 32;

    private final MessageChannel channel;
    private final int selfId;
    private final Clock clock;
    private final CoordConfig config;
    private final LeaderElection election;
    private final SharedMemory shared;
    /** This robot's manager side: requests to itself and its own releases go straight there. */
    private final LockManager manager;

    private final TreeMap<String, Wanted> locks = new TreeMap<>();

    private long requestsSent;
    private long releasesSent;
    private long acquisitions;

    LockClient(MessageChannel channel, Clock clock, CoordConfig config, LeaderElection election, SharedMemory shared,
               LockManager manager) {
        this.channel = channel;
        this.selfId = channel.selfId();
        this.clock = clock;
        this.config = config;
        this.election = election;
        this.shared = shared;
        this.manager = manager;
    }

    /** See {@link LockService#request}. */
    void request(String lock) {
        Wanted wanted = locks.computeIfAbsent(lock, name -> new Wanted());
        if (!wanted.wanted) {
            wanted.wanted = true;
            sendRequest(lock);
        }
    }

    /** See {@link LockService#wants}. */
    boolean wants(String lock) {
        Wanted wanted = locks.get(lock);
        return wanted != null && wanted.wanted;
    }

    /** See {@link LockService#wantedLocks}. */
    int wantedLocks() {
        int count = 0;
        for (Wanted wanted : locks.values()) {
            if (wanted.wanted) {
                count++;
            }
        }
        return count;
    }

    /** See {@link LockService#holds}. */
    boolean holds(String lock) {
        Wanted wanted = locks.get(lock);
        if (wanted == null || !wanted.held) {
            return false;
        }
        if (clock.nowMicros() - wanted.echoMicros < config.leaseMicros()) {
            return true;
        }
        wanted.held = false;
        wanted.remember(wanted.token);
        sendRequest(lock);
        return false;
    }

    /** See {@link LockService#release}. */
    void release(String lock, WriteSet writes) {
        Wanted wanted = locks.get(lock);
        if (wanted == null || !wanted.held) {
            return;
        }
        wanted.held = false;
        wanted.wanted = false;
        wanted.remember(wanted.token);
        wanted.lastRelease = new LockMessages.Release(lock, wanted.token, writes);
        broadcastRelease(wanted.lastRelease);
    }

    long requestsSent() {
        return requestsSent;
    }

    long releasesSent() {
        return releasesSent;
    }

    long acquisitions() {
        return acquisitions;
    }

    /** The periodic retry: requests wanted locks again, and checks the leases of held ones. */
    void tick() {
        for (Map.Entry<String, Wanted> entry : locks.entrySet()) {
            Wanted wanted = entry.getValue();
            if (wanted.wanted && !wanted.held) {
                sendRequest(entry.getKey());
            } else if (wanted.held) {
                holds(entry.getKey());
            }
        }
    }

    private void sendRequest(String lock) {
        int leader = election.leader();
        if (leader < 0) {
            return;
        }
        LockMessages.Request request = new LockMessages.Request(lock, clock.nowMicros());
        if (leader == selfId) {
            manager.onRequest(selfId, request);
        } else {
            channel.send(leader, MessageKind.LOCK_REQUEST, LockMessages.request(request));
            requestsSent++;
        }
    }

    /** Takes a grant, or hands it back if it is not wanted, too late, or already released. */
    void onGrant(LockMessages.Grant grant) {
        Wanted wanted = locks.get(grant.lock());
        if (wanted != null && wanted.held && wanted.token == grant.token()) {
            return;
        }
        if (wanted != null && wanted.used.contains(grant.token())) {
            // Our release was lost: repeat it, writes and all.
            LockMessages.Release last = wanted.lastRelease;
            broadcastRelease(last != null && last.token() == grant.token() ? last
                    : new LockMessages.Release(grant.lock(), grant.token(), WriteSet.NONE));
            return;
        }
        if (wanted == null || !wanted.wanted) {
            // Not wanted (any more): hand it straight back so that the queue moves on.
            broadcastRelease(new LockMessages.Release(grant.lock(), grant.token(), WriteSet.NONE));
            return;
        }
        if (wanted.held) {
            return;
        }
        if (clock.nowMicros() - grant.echoMicros() >= config.leaseMicros()) {
            // Too late to use safely: give it back; the next retry queues this robot again.
            broadcastRelease(new LockMessages.Release(grant.lock(), grant.token(), WriteSet.NONE));
            return;
        }
        shared.mergeUpdates(grant.writes());
        wanted.held = true;
        wanted.token = grant.token();
        wanted.echoMicros = grant.echoMicros();
        wanted.remember(grant.token());
        acquisitions++;
    }

    private void broadcastRelease(LockMessages.Release release) {
        manager.onRelease(selfId, release);
        channel.broadcast(MessageKind.LOCK_RELEASE, LockMessages.release(release));
        releasesSent++;
    }

    /** This robot's side of one lock. */
    private static final class Wanted {
        boolean wanted;
        boolean held;
        long token;
        long echoMicros;
        LockMessages.Release lastRelease;
        /** Tokens this robot has held, newest last: a repeated grant for one is not a new grant. */
        final LinkedHashSet<Long> used = new LinkedHashSet<>();

        void remember(long token) {
            used.add(token);
            while (used.size() > REMEMBERED_TOKENS) {
                used.remove(used.iterator().next());
            }
        }
    }
}
