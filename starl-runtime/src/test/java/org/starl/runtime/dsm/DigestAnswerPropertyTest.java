package org.starl.runtime.dsm;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import org.starl.runtime.codec.ByteWriter;
import org.starl.runtime.net.MessageKind;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.ManualClock;
import org.starl.runtime.trace.TraceSink;

/**
 * How a replica answers a peer's digest, against the rule written out here: every slot it
 * holds in the digest's range with a stamp newer than the one listed (or none listed) goes
 * back in an update, in key order, and an echoing digest is answered with one of its own
 * exactly when the peer lists a valid stamp newer than the one held.
 */
class DigestAnswerPropertyTest {
    private static final int ROBOTS = 12;
    private static final List<String> NAMES = List.of("a", "b", "c");

    @Property(tries = 300)
    void aDigestIsAnsweredWithWhatItShowsMissingOrOlder(@ForAll long seed, @ForAll boolean echo,
                                                        @ForAll @IntRange(min = 0, max = 3) int rangeKind) {
        RandomSource random = RandomSource.seeded(seed);
        Map<SlotKey, Stamp> mine = randomStamps(random);
        Map<SlotKey, Stamp> theirs = randomStamps(random);
        SlotKey from = randomKey(random);
        SlotKey to = rangeKind == 0 ? null : randomKey(random);
        if (to != null && to.compareTo(from) < 0) {
            SlotKey swap = from;
            from = to;
            to = swap;
        }

        ManualClock clock = new ManualClock();
        DirectChannels network = new DirectChannels(clock, ROBOTS);
        SharedMemory memory = new SharedMemory(network.channel(0), ROBOTS, clock, RandomSource.seeded(1),
                TraceSink.NONE, DsmConfig.DEFAULT);
        for (String name : NAMES) {
            memory.singleWriter(name, ValueType.INT, 0L);
        }
        memory.mergeUpdates(WriteSet.of(List.of(update(mine))));
        network.deliverNow(1, 0, MessageKind.DSM_DIGEST, digest(echo, from, to, theirs));

        List<DsmMessages.Entry> expectedEntries = new ArrayList<>();
        boolean theyHoldNewer = false;
        for (SlotKey key : keysIn(from, to)) {
            Stamp held = mine.getOrDefault(key, Stamp.INITIAL);
            Stamp listed = theirs.getOrDefault(key, Stamp.INITIAL);
            if (held.isNewerThan(listed)) {
                expectedEntries.add(new DsmMessages.Entry(key, held, held.major()));
            }
            theyHoldNewer |= listed.isNewerThan(held);
        }
        List<DsmMessages.Entry> sentEntries = new ArrayList<>();
        int digestsSent = 0;
        for (DirectChannels.Sent sent : network.log()) {
            assertThat(sent.to()).as("answers go to the digest's sender").isEqualTo(1);
            if (sent.kind() == MessageKind.DSM_UPDATE) {
                sentEntries.addAll(DsmMessages.readUpdate(sent.payload()));
            } else {
                digestsSent++;
            }
        }
        assertThat(sentEntries).containsExactlyElementsOf(expectedEntries);
        assertThat(digestsSent).as("an echo digest").isEqualTo(echo && theyHoldNewer ? 1 : 0);
    }

    /** Each slot of each variable written or not, at versions 1..4 (the value is the version). */
    private static Map<SlotKey, Stamp> randomStamps(RandomSource random) {
        Map<SlotKey, Stamp> stamps = new TreeMap<>();
        for (String name : NAMES) {
            for (int slot = 0; slot < ROBOTS; slot++) {
                if (random.chance(0.6)) {
                    stamps.put(new SlotKey(name, slot), new Stamp(1 + random.nextInt(4), slot));
                }
            }
        }
        return stamps;
    }

    private static SlotKey randomKey(RandomSource random) {
        return new SlotKey(NAMES.get(random.nextInt(NAMES.size())), random.nextInt(ROBOTS));
    }

    private static List<SlotKey> keysIn(SlotKey from, SlotKey to) {
        List<SlotKey> keys = new ArrayList<>();
        for (String name : NAMES) {
            for (int slot = 0; slot < ROBOTS; slot++) {
                SlotKey key = new SlotKey(name, slot);
                if (key.compareTo(from) >= 0 && (to == null || key.compareTo(to) <= 0)) {
                    keys.add(key);
                }
            }
        }
        return keys;
    }

    private static byte[] update(Map<SlotKey, Stamp> stamps) {
        ByteWriter out = new ByteWriter(64);
        DsmMessages.writeUpdateHeader(out, stamps.size());
        String previous = null;
        for (Map.Entry<SlotKey, Stamp> slot : stamps.entrySet()) {
            DsmMessages.writeEntry(out, new DsmMessages.Entry(slot.getKey(), slot.getValue(), slot.getValue().major()),
                    previous);
            previous = slot.getKey().name();
        }
        return out.toByteArray();
    }

    /** A digest as a peer sends it: the stamps it holds in the range, in key order. */
    private static byte[] digest(boolean echo, SlotKey from, SlotKey to, Map<SlotKey, Stamp> theirs) {
        List<DsmMessages.Version> listed = new ArrayList<>();
        for (Map.Entry<SlotKey, Stamp> slot : theirs.entrySet()) {
            SlotKey key = slot.getKey();
            if (key.compareTo(from) >= 0 && (to == null || key.compareTo(to) <= 0)) {
                listed.add(new DsmMessages.Version(key, slot.getValue()));
            }
        }
        ByteWriter out = new ByteWriter(64);
        DsmMessages.writeDigestHeader(out, echo, from, to, listed.size());
        String previous = null;
        for (DsmMessages.Version version : listed) {
            DsmMessages.writeVersion(out, version, previous);
            previous = version.key().name();
        }
        return out.toByteArray();
    }
}
