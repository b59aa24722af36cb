package org.starl.runtime.dsm;

import java.util.ArrayList;
import java.util.List;
import org.starl.runtime.codec.ByteWriter;
import org.starl.runtime.net.MessageChannel;
import org.starl.runtime.net.MessageKind;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.Clock;

/**
 * The repair of lost updates between replicas. Every period this robot sends a random peer
 * the {@linkplain DsmMessages.Summary summary} of its replica. A peer whose summary is the
 * same does nothing; one whose differs answers with digests of the stamps it holds, and the
 * digests are answered with the values they show missing or older and, if they show the peer
 * holds something newer, with digests the other way.
 */
final class AntiEntropy {
    private final MessageChannel channel;
    private final int selfId;
    private final int participants;
    private final Clock clock;
    private final RandomSource random;
    private final DsmConfig config;
    private final Replica replica;
    private Clock.TaskHandle task;
    /**
     * The full digests of the replica as it was at its change {@link #fullDigestsAt}: built
     * once, and again only after a slot changed, however many peers' summaries differ.
     */
    private List<byte[]> fullDigests;
    private long fullDigestsAt = -1;

    private long updatesSent;
    private long digestsSent;
    private long digestsReceived;

    /** @param random chooses the peer of each round */
    AntiEntropy(MessageChannel channel, int participants, Clock clock, RandomSource random, DsmConfig config,
                Replica replica) {
        this.channel = channel;
        this.selfId = channel.selfId();
        this.participants = participants;
        this.clock = clock;
        this.random = random;
        this.config = config;
        this.replica = replica;
    }

    /** Starts the periodic rounds, the first one a random fraction of a period from now. */
    void start() {
        if (task == null && participants > 1) {
            long period = config.antiEntropyPeriodMicros();
            long offset = (long) (random.nextDouble() * period);
            task = clock.schedulePeriodic(offset, period, this::sendSummary);
        }
    }

    /** Stops the rounds; digests received are still answered. */
    void stop() {
        if (task != null) {
            task.cancel();
            task = null;
        }
    }

    /** Update messages sent in answer to digests. */
    long updatesSent() {
        return updatesSent;
    }

    /** Summaries and digests sent. */
    long digestsSent() {
        return digestsSent;
    }

    /** Summaries and digests received. */
    long digestsReceived() {
        return digestsReceived;
    }

    /** One round: a summary to a random peer, who answers only if the replicas differ. */
    private void sendSummary() {
        channel.send(randomPeer(), MessageKind.DSM_DIGEST, DsmMessages.writeSummary(replica.summary()));
        digestsSent++;
    }

    private int randomPeer() {
        int pick = random.nextInt(participants - 1);
        return pick >= selfId ? pick + 1 : pick;
    }

    /** Answers a summary or a digest from {@code sender}. */
    void onDigest(int sender, byte[] payload) {
        digestsReceived++;
        if (DsmMessages.isSummary(payload)) {
            if (!DsmMessages.readSummary(payload).equals(replica.summary())) {
                sendFullDigests(sender);
            }
            return;
        }
        DsmMessages.Digest digest = DsmMessages.readDigest(payload);
        List<DsmMessages.Entry> missing = new ArrayList<>();
        SlotKey to = digest.to();
        TheirStamps theirs = new TheirStamps(digest.versions());
        replica.forEachWrittenSlot(digest.from(), (variable, position) -> {
            int slot = variable.slotAt(position);
            if (to != null && compare(variable.name, slot, to) > 0) {
                return false;
            }
            Stamp mine = variable.stampAt(position);
            if (mine.isNewerThan(theirs.at(variable.name, slot))) {
                missing.add(new DsmMessages.Entry(new SlotKey(variable.name, slot), mine, variable.valueAt(position)));
            }
            return true;
        });
        if (!missing.isEmpty()) {
            sendEntries(sender, missing);
        }
        if (digest.echo() && replica.anyNewerThanHeld(digest.versions())) {
            channel.send(sender, MessageKind.DSM_DIGEST, buildDigest(digest.from(), digest.to(), false).payload);
            digestsSent++;
        }
    }

    /**
     * The stamps a digest lists, read in key order alongside this replica's held slots, which
     * are asked for in ascending order: a merge of two sorted lists. With a hash table of the
     * digest's hundreds of stamps instead, answering digests took half as long again (a patrol
     * of 1,000 robots). A digest out of order (no robot sends one) can only make slots look
     * missing that are not, and an update too many merges to nothing.
     */
    private static final class TheirStamps {
        private final List<DsmMessages.Version> versions;
        private int next;

        TheirStamps(List<DsmMessages.Version> versions) {
            this.versions = versions;
        }

        /** The stamp listed for slot ({@code name}, {@code slot}), or {@link Stamp#INITIAL}; slots asked in ascending order. */
        Stamp at(String name, int slot) {
            Stamp listed = Stamp.INITIAL;
            for (; next < versions.size(); next++) {
                int order = compare(name, slot, versions.get(next).key());
                if (order < 0) {
                    break;
                }
                if (order == 0) {
                    // Listed more than once (by no robot): the last, as a table of them would keep.
                    listed = versions.get(next).stamp();
                }
            }
            return listed;
        }
    }

    private void sendEntries(int peer, List<DsmMessages.Entry> entries) {
        for (byte[] payload : UpdatePacking.pack(entries, config.maxPayloadBytes())) {
            channel.send(peer, MessageKind.DSM_UPDATE, payload);
            updatesSent++;
        }
    }

    /** Full digests of every written slot, as many datagrams as it takes, asking for an echo. */
    private void sendFullDigests(int peer) {
        if (fullDigests == null || fullDigestsAt != replica.changes()) {
            fullDigests = new ArrayList<>();
            SlotKey from = replica.firstKey();
            while (from != null) {
                DigestBuild digest = buildDigest(from, null, true);
                fullDigests.add(digest.payload);
                from = digest.next;
            }
            fullDigestsAt = replica.changes();
        }
        for (byte[] payload : fullDigests) {
            channel.send(peer, MessageKind.DSM_DIGEST, payload);
            digestsSent++;
        }
    }

    /** A digest's payload, and the first slot it had no room for (null if it covered all it was asked to). */
    private record DigestBuild(byte[] payload, SlotKey next) {
    }

    /**
     * A digest of the non-initial stamps from {@code from} to {@code last} inclusive (null: to the
     * end); if they do not all fit, of as many as fit, and the range ends at the last one listed.
     */
    private DigestBuild buildDigest(SlotKey from, SlotKey last, boolean echo) {
        ByteWriter body = new ByteWriter(256);
        int[] count = {0};
        String[] previous = {null};
        SlotKey[] next = {null};
        // The last slot listed, kept as its place: a key is made only for the one a range ends at.
        ReplicatedVariable<?>[] lastVariable = {null};
        int[] lastPosition = {0};
        int budget = config.maxPayloadBytes() - 24 - 8 * (from.name().length() + (last == null ? 0 : last.name().length()));
        replica.forEachWrittenSlot(from, (variable, position) -> {
            int slot = variable.slotAt(position);
            if (last != null && compare(variable.name, slot, last) > 0) {
                return false;
            }
            int before = body.size();
            DsmMessages.writeVersion(body, variable.name, slot, variable.stampAt(position), previous[0]);
            if (body.size() > budget) {
                body.truncate(before);
                next[0] = new SlotKey(variable.name, slot);
                return false;
            }
            previous[0] = variable.name;
            lastVariable[0] = variable;
            lastPosition[0] = position;
            count[0]++;
            return true;
        });
        SlotKey lastListed = lastVariable[0] == null ? null
                : new SlotKey(lastVariable[0].name, lastVariable[0].slotAt(lastPosition[0]));
        SlotKey to = next[0] != null ? lastListed : last;
        if (next[0] != null && lastListed == null) {
            // Not even one stamp fit (an absurdly long name): cover just the slot we stopped at.
            to = from;
        }
        ByteWriter payload = new ByteWriter(body.size() + 32);
        DsmMessages.writeDigestHeader(payload, echo, from, to, count[0]);
        payload.writeBytes(body.toByteArray());
        return new DigestBuild(payload.toByteArray(), next[0]);
    }

    /** The order of slot ({@code name}, {@code slot}) against {@code key}, as {@link SlotKey#compareTo}. */
    private static int compare(String name, int slot, SlotKey key) {
        int byName = name.compareTo(key.name());
        return byName != 0 ? byName : Integer.compare(slot, key.slot());
    }
}
