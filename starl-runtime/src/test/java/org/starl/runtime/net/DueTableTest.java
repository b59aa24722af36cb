package org.starl.runtime.net;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.HashMap;
import java.util.List;
import java.util.Map;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.LongRange;
import net.jqwik.api.constraints.Size;
import org.junit.jupiter.api.Test;

/** The table of buckets by due time answers as a map from due time to bucket does. */
class DueTableTest {

    /**
     * Random puts of absent due times, removals and lookups, the due times crowded into a
     * narrow span (so that they meet in the table and runs form), checked against a HashMap.
     */
    @Property(tries = 300)
    void answersAsAMapOfDueTimesDoes(@ForAll @Size(max = 600) List<@LongRange(min = 0, max = 400) Long> ops,
                                     @ForAll @LongRange(min = 0, max = 1_000_000_000_000L) long base) {
        DueTable<String> table = new DueTable<>();
        Map<Long, String> expected = new HashMap<>();
        int k = 0;
        for (long op : ops) {
            long due = base + op / 2 * 100 + (op % 3);
            if (op % 2 == 0 && !expected.containsKey(due)) {
                String bucket = "b" + k++;
                table.put(due, bucket);
                expected.put(due, bucket);
            } else {
                assertThat(table.remove(due)).isEqualTo(expected.remove(due));
            }
            assertThat(table.size()).isEqualTo(expected.size());
            assertThat(table.get(due)).isEqualTo(expected.get(due));
        }
        for (Map.Entry<Long, String> entry : expected.entrySet()) {
            assertThat(table.get(entry.getKey())).isEqualTo(entry.getValue());
        }
        for (long due = base - 3; due < base + 20_300; due++) {
            assertThat(table.get(due)).isEqualTo(expected.get(due));
        }
    }

    @Test
    void thousandsPendingAtOnceAndAllRemovedLeaveItEmpty() {
        DueTable<Long> table = new DueTable<>();
        for (long due = 0; due < 5_000; due++) {
            table.put(due * 7919, due);
        }
        assertThat(table.size()).isEqualTo(5_000);
        for (long due = 4_999; due >= 0; due--) {
            assertThat(table.get(due * 7919)).isEqualTo(due);
            assertThat(table.remove(due * 7919)).isEqualTo(due);
            assertThat(table.get(due * 7919)).isNull();
        }
        assertThat(table.size()).isZero();
        assertThat(table.remove(0)).isNull();
    }

    @Test
    void aNullBucketIsRefused() {
        assertThatThrownBy(() -> new DueTable<String>().put(5, null)).isInstanceOf(IllegalArgumentException.class);
    }
}
