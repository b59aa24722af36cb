package org.starl.runtime.coord;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Collections;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.function.Consumer;
import org.starl.runtime.dsm.SharedMemory;
import org.starl.runtime.dsm.WriteSet;
import org.starl.runtime.net.FrameCodec;
import org.starl.runtime.net.MessageChannel;
import org.starl.runtime.net.MessageKind;
import org.starl.runtime.time.Clock;

/**
 * The manager's side of the locks of atomic blocks: active on the {@link LeaderElection
 * leader} alone. It queues requesters in arrival order (FIFO, each at most once), grants a
 * free lock to the head under a fresh token with the writes of earlier holders, sends the
 * grant again every retry period until released, and takes it back when its lease ends. A
 * robot that becomes leader waits one lease before its first grant. Every robot, manager or
 * not, merges the writes of each release and learns which variables the lock protects, so
 * that it can pass them on should it become the manager. See {@link LockService}.
 */
final class LockManager {
    private static final int GRANT_BUDGET_BYTES = FrameCodec.MAX_PAYLOAD_BYTES - 64 - LockMessages.MAX_LOCK_NAME_CHARS;

    private final MessageChannel channel;
    private final int selfId;
    private final Clock clock;
    private final CoordConfig config;
    private final LeaderElection election;
    private final SharedMemory shared;
    /** Where grants to this robot itself go: its own client side. */
    private final Consumer<LockMessages.Grant> localGrants;

    private final TreeMap<String, Managed> managed = new TreeMap<>();
    /** For each lock, the shared variables written under it (learned from releases). */
    private final Map<String, Set<String>> protectedVariables = new HashMap<>();
    private long managingSinceMicros = -1;
    private long nextTokenCounter;

    private long grantsSent;

    LockManager(MessageChannel channel, Clock clock, CoordConfig config, LeaderElection election, SharedMemory shared,
                Consumer<LockMessages.Grant> localGrants) {
        this.channel = channel;
        this.selfId = channel.selfId();
        this.clock = clock;
        this.config = config;
        this.election = election;
        this.shared = shared;
        this.localGrants = localGrants;
    }

    /** Grants sent to remote holders so far. */
    long grantsSent() {
        return grantsSent;
    }

    private boolean managing() {
        if (election.leader() != selfId) {
            managingSinceMicros = -1;
            managed.clear();
            return false;
        }
        if (managingSinceMicros < 0) {
            managingSinceMicros = clock.nowMicros();
        }
        return true;
    }

    /** Queues {@code sender}'s request if this robot manages the locks. */
    void onRequest(int sender, LockMessages.Request request) {
        if (!managing()) {
            return;
        }
        Managed lock = managed.computeIfAbsent(request.lock(), name -> new Managed());
        if (lock.holder == sender) {
            sendGrant(request.lock(), lock);
            return;
        }
        lock.requestMicros.put(sender, request.sentMicros());
        if (!lock.queue.contains(sender)) {
            lock.queue.add(sender);
        }
        tryGrant(request.lock(), lock);
    }

    /** Merges a release's writes, learns what the lock protects and, if managing, frees the lock. */
    void onRelease(int sender, LockMessages.Release release) {
        Set<String> names = shared.mergeUpdates(release.writes());
        protectedVariables.computeIfAbsent(release.lock(), name -> new TreeSet<>()).addAll(names);
        Managed lock = managed.get(release.lock());
        if (lock != null && lock.holder == sender && lock.token == release.token() && managing()) {
            lock.holder = -1;
            tryGrant(release.lock(), lock);
        }
    }

    private void tryGrant(String name, Managed lock) {
        long now = clock.nowMicros();
        if (lock.holder >= 0 || lock.queue.isEmpty() || now - managingSinceMicros < config.leaseMicros()) {
            return;
        }
        lock.holder = lock.queue.poll();
        lock.token = ((long) selfId << 40) | ++nextTokenCounter;
        lock.echoMicros = lock.requestMicros.remove(lock.holder);
        lock.leaseEndMicros = now + config.leaseMicros();
        sendGrant(name, lock);
    }

    private void sendGrant(String name, Managed lock) {
        List<byte[]> updates = new ArrayList<>();
        int budget = GRANT_BUDGET_BYTES;
        Set<String> names = protectedVariables.getOrDefault(name, Collections.emptySet());
        for (byte[] update : shared.encodeVariables(names).payloads()) {
            // What does not fit still reaches the holder through the shared memory's anti-entropy.
            if (LockMessages.encodedSize(update) > budget) {
                break;
            }
            budget -= LockMessages.encodedSize(update);
            updates.add(update);
        }
        LockMessages.Grant grant = new LockMessages.Grant(name, lock.token, lock.echoMicros, WriteSet.of(updates));
        if (lock.holder == selfId) {
            clock.execute(() -> localGrants.accept(grant));
        } else {
            channel.send(lock.holder, MessageKind.LOCK_GRANT, LockMessages.grant(grant));
            grantsSent++;
        }
    }

    /** The periodic retry: ends expired leases, repeats grants, grants free locks. */
    void tick() {
        if (!managing()) {
            return;
        }
        long now = clock.nowMicros();
        for (Map.Entry<String, Managed> entry : managed.entrySet()) {
            Managed lock = entry.getValue();
            if (lock.holder >= 0 && now >= lock.leaseEndMicros) {
                lock.holder = -1;
            }
            if (lock.holder >= 0) {
                sendGrant(entry.getKey(), lock);
            } else {
                tryGrant(entry.getKey(), lock);
            }
        }
    }

    /** The manager's side of one lock. */
    private static final class Managed {
        final ArrayDeque<Integer> queue = new ArrayDeque<>();
        final Map<Integer, Long> requestMicros = new HashMap<>();
        int holder = -1;
        long token;
        long echoMicros;
        long leaseEndMicros;
    }
}
