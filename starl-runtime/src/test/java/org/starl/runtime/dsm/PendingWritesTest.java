package org.starl.runtime.dsm;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

class PendingWritesTest {

    @Test
    void theFirstNoteOfASlotIsWhatItHeldBeforeTheEffect() {
        PendingWrites pending = new PendingWrites();
        assertThat(pending.isEmpty()).isTrue();
        pending.record(new SlotKey("b", 2), 10L, Stamp.INITIAL);
        pending.record(new SlotKey("a", -1), "old", new Stamp(4, 1));
        pending.record(new SlotKey("b", 2), 11L, new Stamp(1, 2));
        assertThat(pending.isEmpty()).isFalse();
        assertThat(pending.takeUndo()).as("in key order, each slot's first note").containsExactly(
                new DsmMessages.Entry(new SlotKey("a", -1), new Stamp(4, 1), "old"),
                new DsmMessages.Entry(new SlotKey("b", 2), Stamp.INITIAL, 10L));
        assertThat(pending.isEmpty()).isTrue();
    }

    @Test
    void takingTheWrittenSlotsForgetsThem() {
        PendingWrites pending = new PendingWrites();
        pending.record(new SlotKey("z", 0), 1L, Stamp.INITIAL);
        pending.record(new SlotKey("m", 1), 2L, Stamp.INITIAL);
        assertThat(pending.takeWritten()).containsExactly(new SlotKey("m", 1), new SlotKey("z", 0));
        assertThat(pending.isEmpty()).isTrue();
        assertThat(pending.takeUndo()).isEmpty();
    }
}
