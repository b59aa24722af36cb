package org.starl.runtime.dsm;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class UpdatePackingTest {
    private static final int MAX_PAYLOAD_BYTES = 200;

    private static List<DsmMessages.Entry> entries(int count, String text) {
        List<DsmMessages.Entry> entries = new ArrayList<>();
        for (int slot = 0; slot < count; slot++) {
            entries.add(new DsmMessages.Entry(new SlotKey("word", slot), new Stamp(slot + 1, slot), text + slot));
        }
        return entries;
    }

    @Test
    void entriesThatFitOnePayloadTravelInOne() {
        List<DsmMessages.Entry> entries = entries(3, "x");
        List<byte[]> payloads = UpdatePacking.pack(entries, MAX_PAYLOAD_BYTES);
        assertThat(payloads).hasSize(1);
        assertThat(UpdatePacking.unpack(payloads.get(0))).containsExactlyElementsOf(entries);
    }

    @Test
    void manyEntriesSpreadOverPayloadsWithinTheLimitInTheirOrder() {
        List<DsmMessages.Entry> entries = entries(40, "a value of some length ");
        List<byte[]> payloads = UpdatePacking.pack(entries, MAX_PAYLOAD_BYTES);
        assertThat(payloads).hasSizeGreaterThan(1).allMatch(payload -> payload.length <= MAX_PAYLOAD_BYTES);
        List<DsmMessages.Entry> read = new ArrayList<>();
        for (byte[] payload : payloads) {
            read.addAll(UpdatePacking.unpack(payload));
        }
        assertThat(read).as("every entry once, none split, in order").containsExactlyElementsOf(entries);
    }

    @Test
    void anEntryLargerThanAPayloadGetsOneOfItsOwn() {
        List<DsmMessages.Entry> entries = new ArrayList<>(entries(1, "short"));
        entries.add(new DsmMessages.Entry(new SlotKey("big", -1), new Stamp(9, 1), "y".repeat(300)));
        entries.addAll(entries(1, "after"));
        List<byte[]> payloads = UpdatePacking.pack(entries, MAX_PAYLOAD_BYTES);
        assertThat(payloads).hasSize(3);
        assertThat(UpdatePacking.unpack(payloads.get(1))).containsExactly(entries.get(1));
    }

    @Test
    void noEntriesMakeNoPayload() {
        assertThat(UpdatePacking.pack(new ArrayList<>(), MAX_PAYLOAD_BYTES)).isEmpty();
    }
}
