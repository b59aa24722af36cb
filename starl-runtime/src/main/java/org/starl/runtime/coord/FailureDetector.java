package org.starl.runtime.coord;

import java.util.Arrays;
import org.starl.runtime.codec.ByteReader;
import org.starl.runtime.codec.ByteWriter;
import org.starl.runtime.net.MessageChannel;
import org.starl.runtime.net.MessageKind;
import org.starl.runtime.time.Clock;
import org.starl.runtime.util.IdLongTable;

/**
 * A heartbeat failure detector: every {@link CoordConfig#heartbeatPeriodMicros()} this robot
 * broadcasts a heartbeat; a peer is trusted while its last heartbeat is at most
 * {@link CoordConfig#suspectTimeoutMicros()} old, suspected otherwise (crashed, cut off, or
 * not started), and trusted again as soon as a heartbeat arrives. Eventually accurate once
 * messages flow: with loss p per heartbeat, a live peer is falsely suspected only after
 * timeout/period heartbeats in a row are lost.
 */
public final class FailureDetector {
    private static final int VERSION = 1;

    private final MessageChannel channel;
    private final int selfId;
    private final Clock clock;
    private final CoordConfig config;
    private final int participants;
    /** The last heartbeat of each peer ever heard: sized by the peers in reach, not by the group. */
    private final IdLongTable lastHeardMicros;
    private long startMicros = -1;
    private long heartbeatsSent;
    private Clock.TaskHandle task;

    /** A detector for robot {@code channel.selfId()} of {@code participants}. */
    public FailureDetector(MessageChannel channel, int participants, Clock clock, CoordConfig config) {
        this.channel = channel;
        this.selfId = channel.selfId();
        this.clock = clock;
        this.config = config;
        this.participants = participants;
        this.lastHeardMicros = new IdLongTable(Math.max(1, participants));
        channel.subscribe(MessageKind.HEARTBEAT, this::onHeartbeat);
    }

    /** Starts the heartbeats, the first one now. */
    public void start() {
        if (task == null) {
            startMicros = clock.nowMicros();
            task = clock.schedulePeriodic(0, config.heartbeatPeriodMicros(), this::beat);
        }
    }

    /** Stops the heartbeats; peers will suspect this robot. */
    public void stop() {
        if (task != null) {
            task.cancel();
            task = null;
        }
    }

    /** The number of participants. */
    public int participants() {
        return participants;
    }

    /** This robot's id. */
    public int selfId() {
        return selfId;
    }

    /** True if {@code id} is this robot, or a peer heard from within the timeout. */
    public boolean trusts(int id) {
        if (id == selfId) {
            return true;
        }
        long last = lastHeardMicros.get(id, Long.MIN_VALUE);
        return last != Long.MIN_VALUE && clock.nowMicros() - last <= config.suspectTimeoutMicros();
    }

    /**
     * The ids {@link #trusts} holds true for now, this robot's among them, in ascending order:
     * only peers ever heard can be, so this costs the peers in reach, not the group.
     */
    public int[] trusted() {
        long now = clock.nowMicros();
        int[] ids = new int[lastHeardMicros.size() + 1];
        int count = 0;
        boolean selfAdded = false;
        for (int position = 0; position < lastHeardMicros.size(); position++) {
            int id = lastHeardMicros.idAt(position);
            if (!selfAdded && selfId < id) {
                ids[count++] = selfId;
                selfAdded = true;
            }
            if (now - lastHeardMicros.valueAt(position) <= config.suspectTimeoutMicros()) {
                ids[count++] = id;
            }
        }
        if (!selfAdded) {
            ids[count++] = selfId;
        }
        return count == ids.length ? ids : Arrays.copyOf(ids, count);
    }

    /** How many peers this detector keeps a heartbeat time for: those it ever heard. */
    public int peersKnown() {
        return lastHeardMicros.size();
    }

    /**
     * True once a whole timeout has passed since start: from then on every peer that was live
     * and connected has been heard from (with high probability), so trust means something.
     */
    public boolean settled() {
        return startMicros >= 0 && clock.nowMicros() - startMicros >= config.suspectTimeoutMicros();
    }

    /** True while the heartbeats run: between {@link #start()} and {@link #stop()}. */
    public boolean running() {
        return task != null;
    }

    /** True while the detector runs and has not settled yet: the leader is still unknown here. */
    public boolean settling() {
        return running() && !settled();
    }

    /** Heartbeats sent so far. */
    public long heartbeatsSent() {
        return heartbeatsSent;
    }

    private void beat() {
        channel.broadcast(MessageKind.HEARTBEAT, new ByteWriter(1).writeByte(VERSION).toByteArray());
        heartbeatsSent++;
    }

    private void onHeartbeat(int sender, byte[] payload) {
        ByteReader in = new ByteReader(payload);
        in.readByte();
        in.expectEnd();
        if (sender >= 0 && sender < participants && sender != selfId) {
            lastHeardMicros.put(sender, clock.nowMicros());
        }
    }
}
