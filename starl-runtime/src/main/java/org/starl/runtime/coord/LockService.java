package org.starl.runtime.coord;

import org.starl.runtime.dsm.SharedMemory;
import org.starl.runtime.dsm.WriteSet;
import org.starl.runtime.net.MessageChannel;
import org.starl.runtime.net.MessageKind;
import org.starl.runtime.time.Clock;

/**
 * Group-wide locks for {@code atomic} blocks, one per block name, granted by a central
 * manager: the {@link LeaderElection leader}. Every robot runs both sides: its own requests
 * ({@link LockClient}) and, while it leads, the manager's queue ({@link LockManager}).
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
    private final Clock clock;
    private final CoordConfig config;
    private final LockManager manager;
    private final LockClient client;
    private Clock.TaskHandle task;

    /** The lock service of robot {@code channel.selfId()}. */
    public LockService(MessageChannel channel, Clock clock, CoordConfig config, LeaderElection election,
                       SharedMemory shared) {
        this.clock = clock;
        this.config = config;
        this.manager = new LockManager(channel, clock, config, election, shared, this::grantToSelf);
        this.client = new LockClient(channel, clock, config, election, shared, manager);
        channel.subscribe(MessageKind.LOCK_REQUEST, (sender, payload) ->
                manager.onRequest(sender, LockMessages.readRequest(payload)));
        channel.subscribe(MessageKind.LOCK_GRANT, (sender, payload) -> client.onGrant(LockMessages.readGrant(payload)));
        channel.subscribe(MessageKind.LOCK_RELEASE, (sender, payload) ->
                manager.onRelease(sender, LockMessages.readRelease(payload)));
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
        client.request(lock);
    }

    /** True while this robot wants {@code lock} or holds it. */
    public boolean wants(String lock) {
        return client.wants(lock);
    }

    /** True if any lock is wanted or held here. */
    public boolean wantsAny() {
        return client.wantedLocks() > 0;
    }

    /** How many locks this robot wants or holds: requested and not yet released. Read-only. */
    public int wantedLocks() {
        return client.wantedLocks();
    }

    /**
     * True if this robot holds {@code lock} and its lease is still good. A grant whose lease ran
     * out is given up (and requested again, since it is still wanted).
     */
    public boolean holds(String lock) {
        return client.holds(lock);
    }

    /**
     * Releases {@code lock}, handing on {@code writes}: the shared writes made while holding it,
     * as {@link SharedMemory#publishPending()} returned them. Does nothing if not held.
     */
    public void release(String lock, WriteSet writes) {
        client.release(lock, writes);
    }

    /** Lock messages sent so far: requests, grants, releases (a broadcast counts once per peer). */
    public long messagesSent() {
        return requestsSent() + grantsSent() + releasesSent();
    }

    /** Requests sent to a remote manager so far. */
    public long requestsSent() {
        return client.requestsSent();
    }

    /** Grants sent to remote holders so far. */
    public long grantsSent() {
        return manager.grantsSent();
    }

    /** Releases broadcast so far. */
    public long releasesSent() {
        return client.releasesSent();
    }

    /** Grants this robot has accepted. */
    public long acquisitions() {
        return client.acquisitions();
    }

    private void grantToSelf(LockMessages.Grant grant) {
        client.onGrant(grant);
    }

    private void tick() {
        client.tick();
        manager.tick();
    }

    private static void checkName(String lock) {
        if (lock.isEmpty() || lock.length() > LockMessages.MAX_LOCK_NAME_CHARS) {
            throw new IllegalArgumentException("lock name must have 1.." + LockMessages.MAX_LOCK_NAME_CHARS + " chars");
        }
    }
}
