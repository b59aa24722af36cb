package org.starl.runtime.coord;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Collections;
import java.util.HashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import org.starl.runtime.dsm.SharedMemory;
import org.starl.runtime.net.FrameCodec;
import org.starl.runtime.net.MessageChannel;
import org.starl.runtime.net.MessageKind;
import org.starl.runtime.time.Clock;

/**
 * Group-wide locks for {@code atomic} blocks, one per block name, granted by a central
 * manager: the {@link LeaderElection leader}.
 *
 * <ul>
 *   <li><b>Requests.</b> A robot that wants a lock sends a request to the leader, again every
 *       {@link CoordConfig#lockRetryMicros()} until granted. The request carries its send time on
 *       the requester's own clock.</li>
 *   <li><b>Grants.</b> The manager queues requesters in arrival order (FIFO, each at most once,
 *       so no robot starves while others keep winning) and grants the lock to the head when it
 *       is free, under a fresh token, echoing the requester's send time, and sends the grant
 *       again every retry period until released. The grant carries the manager's copy of every
 *       shared variable written under this lock, so the new holder sees the writes of all
 *       earlier holders even if the shared memory lost them.</li>
 *   <li><b>Leases.</b> The manager takes the lock back {@link CoordConfig#leaseMicros()} after
 *       granting it; the holder uses a grant only while less than a lease has passed since the
 *       request it echoes was sent (on its own clock, so clock offsets do not matter). As the
 *       request was sent before the grant, the holder stops using a grant before the manager
 *       reuses it, and a crashed holder loses the lock when the lease expires.</li>
 *   <li><b>Releases</b> are broadcast, with the holder's writes; every robot merges the writes and
 *       remembers which variables the lock protects, so that a later manager can pass them on.
 *       A holder answers a repeated grant for a token it released by repeating its release.</li>
 *   <li><b>Manager changes.</b> A robot that becomes leader waits one lease before its first
 *       grant, so that any grant of the previous manager has expired.</li>
 * </ul>
 * Mutual exclusion holds whenever the robots agree on the leader (which the failure detector
 * makes true once messages flow); all of it runs on the robot's clock and never blocks.
 */
public final class LockService {
    private static final int REMEMBERED_TOKENS = 32;
    private static final int GRANT_BUDGET_BYTES = FrameCodec.MAX_PAYLOAD_BYTES - 64 - LockMessages.MAX_LOCK_NAME_CHARS;

    private final MessageChannel channel;
    private final int selfId;
    private final Clock clock;
    private final CoordConfig config;
    private final LeaderElection election;
    private final SharedMemory shared;

    private final TreeMap<String, Wanted> client = new TreeMap<>();
    private final TreeMap<String, Managed> managed = new TreeMap<>();
    /** For each lock, the shared variables written under it (learned from releases). */
    private final Map<String, Set<String>> protectedVariables = new HashMap<>();
    private long managingSinceMicros = -1;
    private long nextTokenCounter;
    private Clock.TaskHandle task;

    private long requestsSent;
    private long grantsSent;
    private long releasesSent;
    private long acquisitions;

    /** The lock service of robot {@code channel.selfId()}. */
    public LockService(MessageChannel channel, Clock clock, CoordConfig config, LeaderElection election,
                       SharedMemory shared) {
        this.channel = channel;
        this.selfId = channel.selfId();
        this.clock = clock;
        this.config = config;
        this.election = election;
        this.shared = shared;
        channel.subscribe(MessageKind.LOCK_REQUEST, (sender, payload) ->
                onRequest(sender, LockMessages.readRequest(payload)));
        channel.subscribe(MessageKind.LOCK_GRANT, (sender, payload) -> onGrant(sender, LockMessages.readGrant(payload)));
        channel.subscribe(MessageKind.LOCK_RELEASE, (sender, payload) ->
                onRelease(sender, LockMessages.readRelease(payload)));
    }

    /** Starts the retries. */
    public void start() {
        if (task == null) {
            task = clock.schedulePeriodic(config.lockRetryMicros(), config.lockRetryMicros(), this::tick);
        }
    }

    /** Stops the retries; messages are still answered. */
    public void stop() {
        if (task != null) {
            task.cancel();
            task = null;
        }
    }

    /** Asks for {@code lock}, unless this robot already wants or holds it. Does not block. */
    public void request(String lock) {
        checkName(lock);
        Wanted wanted = client.computeIfAbsent(lock, name -> new Wanted());
        if (!wanted.wanted) {
            wanted.wanted = true;
            sendRequest(lock);
        }
    }

    /** True while this robot wants {@code lock} or holds it. */
    public boolean wants(String lock) {
        Wanted wanted = client.get(lock);
        return wanted != null && wanted.wanted;
    }

    /** True if any lock is wanted or held here. */
    public boolean wantsAny() {
        for (Wanted wanted : client.values()) {
            if (wanted.wanted) {
                return true;
            }
        }
        return false;
    }

    /** How many locks this robot wants or holds: requested and not yet released. Read-only. */
    public int wantedLocks() {
        int count = 0;
        for (Wanted wanted : client.values()) {
            if (wanted.wanted) {
                count++;
            }
        }
        return count;
    }

    /**
     * True if this robot holds {@code lock} and its lease is still good. A grant whose lease ran
     * out is given up (and requested again, since it is still wanted).
     */
    public boolean holds(String lock) {
        Wanted wanted = client.get(lock);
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

    /**
     * Releases {@code lock}, handing on {@code updates}: the shared writes made while holding it,
     * as {@link SharedMemory#publishPendingUpdates()} returned them. Does nothing if not held.
     */
    public void release(String lock, List<byte[]> updates) {
        Wanted wanted = client.get(lock);
        if (wanted == null || !wanted.held) {
            return;
        }
        wanted.held = false;
        wanted.wanted = false;
        wanted.remember(wanted.token);
        wanted.lastRelease = new LockMessages.Release(lock, wanted.token, new ArrayList<>(updates));
        broadcastRelease(wanted.lastRelease);
    }

    /** Lock messages sent so far: requests, grants, releases (a broadcast counts once per peer). */
    public long messagesSent() {
        return requestsSent + grantsSent + releasesSent;
    }

    /** Requests sent to a remote manager so far. */
    public long requestsSent() {
        return requestsSent;
    }

    /** Grants sent to remote holders so far. */
    public long grantsSent() {
        return grantsSent;
    }

    /** Releases broadcast so far. */
    public long releasesSent() {
        return releasesSent;
    }

    /** Grants this robot has accepted. */
    public long acquisitions() {
        return acquisitions;
    }

    // ---- client side ---------------------------------------------------------------------

    private void sendRequest(String lock) {
        int leader = election.leader();
        if (leader < 0) {
            return;
        }
        LockMessages.Request request = new LockMessages.Request(lock, clock.nowMicros());
        if (leader == selfId) {
            onRequest(selfId, request);
        } else {
            channel.send(leader, MessageKind.LOCK_REQUEST, LockMessages.request(request));
            requestsSent++;
        }
    }

    private void onGrant(int sender, LockMessages.Grant grant) {
        Wanted wanted = client.get(grant.lock());
        if (wanted != null && wanted.held && wanted.token == grant.token()) {
            return;
        }
        if (wanted != null && wanted.used.contains(grant.token())) {
            // Our release was lost: repeat it, writes and all.
            LockMessages.Release last = wanted.lastRelease;
            broadcastRelease(last != null && last.token() == grant.token() ? last
                    : new LockMessages.Release(grant.lock(), grant.token(), Collections.emptyList()));
            return;
        }
        if (wanted == null || !wanted.wanted) {
            // Not wanted (any more): hand it straight back so that the queue moves on.
            broadcastRelease(new LockMessages.Release(grant.lock(), grant.token(), Collections.emptyList()));
            return;
        }
        if (wanted.held) {
            return;
        }
        if (clock.nowMicros() - grant.echoMicros() >= config.leaseMicros()) {
            // Too late to use safely: give it back; the next retry queues this robot again.
            broadcastRelease(new LockMessages.Release(grant.lock(), grant.token(), Collections.emptyList()));
            return;
        }
        shared.mergeUpdates(grant.updates());
        wanted.held = true;
        wanted.token = grant.token();
        wanted.echoMicros = grant.echoMicros();
        wanted.remember(grant.token());
        acquisitions++;
    }

    private void broadcastRelease(LockMessages.Release release) {
        onRelease(selfId, release);
        channel.broadcast(MessageKind.LOCK_RELEASE, LockMessages.release(release));
        releasesSent++;
    }

    // ---- manager side --------------------------------------------------------------------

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

    private void onRequest(int sender, LockMessages.Request request) {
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

    private void onRelease(int sender, LockMessages.Release release) {
        Set<String> names = shared.mergeUpdates(release.updates());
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
        for (byte[] update : shared.encodeVariables(names)) {
            // What does not fit still reaches the holder through the shared memory's anti-entropy.
            if (LockMessages.encodedSize(update) > budget) {
                break;
            }
            budget -= LockMessages.encodedSize(update);
            updates.add(update);
        }
        LockMessages.Grant grant = new LockMessages.Grant(name, lock.token, lock.echoMicros, updates);
        if (lock.holder == selfId) {
            clock.execute(() -> onGrant(selfId, grant));
        } else {
            channel.send(lock.holder, MessageKind.LOCK_GRANT, LockMessages.grant(grant));
            grantsSent++;
        }
    }

    private void tick() {
        for (Map.Entry<String, Wanted> entry : client.entrySet()) {
            Wanted wanted = entry.getValue();
            if (wanted.wanted && !wanted.held) {
                sendRequest(entry.getKey());
            } else if (wanted.held) {
                holds(entry.getKey());
            }
        }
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

    private static void checkName(String lock) {
        if (lock.isEmpty() || lock.length() > LockMessages.MAX_LOCK_NAME_CHARS) {
            throw new IllegalArgumentException("lock name must have 1.." + LockMessages.MAX_LOCK_NAME_CHARS + " chars");
        }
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
