package org.starl.runtime.coord;

import org.starl.runtime.codec.ByteReader;
import org.starl.runtime.codec.ByteWriter;
import org.starl.runtime.net.MessageChannel;
import org.starl.runtime.net.MessageKind;
import org.starl.runtime.time.Clock;
import org.starl.runtime.util.IdLongTable;

/**
 * Barriers, {@code barrier(k)}: calling it means this robot has reached barrier k (and every
 * lower one); it returns true once every participant the failure detector trusts has reported
 * reaching k. Each robot broadcasts the highest barrier it reached when that changes and then
 * every heartbeat period, so losses are repaired; reports only grow, so duplicates and
 * reordering change nothing. A crashed participant stops being trusted after the suspicion
 * timeout and is then dropped from the barrier. Once barrier k has been passed here it stays
 * passed. Nothing passes before the detector has settled, so that live robots are heard from.
 */
public final class Barriers {
    private static final int MAX_BARRIER = Integer.MAX_VALUE;

    private final MessageChannel channel;
    private final int selfId;
    private final Clock clock;
    private final CoordConfig config;
    private final FailureDetector detector;
    /** The highest barrier each robot heard of (this one included) reached: sized by those heard, not by the group. */
    private final IdLongTable reached;
    private long passed;
    private long messagesSent;
    private Clock.TaskHandle task;

    /** Barriers for robot {@code channel.selfId()}, over {@code detector}'s trust. */
    public Barriers(MessageChannel channel, Clock clock, CoordConfig config, FailureDetector detector) {
        this.channel = channel;
        this.selfId = channel.selfId();
        this.clock = clock;
        this.config = config;
        this.detector = detector;
        this.reached = new IdLongTable(Math.max(1, detector.participants()));
        channel.subscribe(MessageKind.BARRIER_STATE, this::onState);
    }

    /** Starts the periodic reports (sent only once this robot has reached a barrier). */
    public void start() {
        if (task == null) {
            task = clock.schedulePeriodic(config.heartbeatPeriodMicros(), config.heartbeatPeriodMicros(), this::report);
        }
    }

    /** Stops the reports. */
    public void stop() {
        if (task != null) {
            task.cancel();
            task = null;
        }
    }

    /**
     * {@code barrier(k)}: records that this robot reached barrier {@code k}; true once every
     * trusted participant has reached it.
     *
     * @throws IllegalArgumentException if {@code k} is not in 1..2<sup>31</sup>-1
     */
    public boolean barrier(long k) {
        if (k < 1 || k > MAX_BARRIER) {
            throw new IllegalArgumentException("barrier number must be in 1.." + MAX_BARRIER + ", was " + k);
        }
        if (k > reached(selfId)) {
            reached.put(selfId, k);
            report();
        }
        if (k <= passed) {
            return true;
        }
        if (!passable(k)) {
            return false;
        }
        passed = k;
        return true;
    }

    /**
     * The barrier this robot has reached (called {@code barrier(k)} for) and cannot pass yet,
     * or 0 if it waits at none. One it could pass now is not waited at: the program's next call
     * passes it. Read-only.
     */
    public long waitingAt() {
        long k = reached(selfId);
        return k <= passed || passable(k) ? 0 : k;
    }

    /** True once the detector has settled and every participant it trusts has reached {@code k}. */
    private boolean passable(long k) {
        if (!detector.settled()) {
            return false;
        }
        for (int id : detector.trusted()) {
            if (reached(id) < k) {
                return false;
            }
        }
        return true;
    }

    /** The highest barrier robot {@code id} is known here to have reached. */
    public long reached(int id) {
        return reached.get(id, 0);
    }

    /** Barrier reports sent so far. */
    public long messagesSent() {
        return messagesSent;
    }

    private void report() {
        if (reached(selfId) == 0) {
            return;
        }
        channel.broadcast(MessageKind.BARRIER_STATE, new ByteWriter(6).writeVarLong(reached(selfId)).toByteArray());
        messagesSent++;
    }

    private void onState(int sender, byte[] payload) {
        ByteReader in = new ByteReader(payload);
        long k = in.readVarLong();
        in.expectEnd();
        if (sender < 0 || sender >= detector.participants() || sender == selfId || k < 0 || k > MAX_BARRIER) {
            return;
        }
        if (k > reached(sender)) {
            reached.put(sender, k);
        }
    }
}
