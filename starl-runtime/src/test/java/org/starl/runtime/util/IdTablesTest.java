package org.starl.runtime.util;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;

class IdTablesTest {
    @Test
    void aLongTableHoldsTheIdsPutInAscendingOrder() {
        IdLongTable table = new IdLongTable(10_000);
        for (int id : new int[] {9999, 3, 4242, 3, 0}) {
            table.put(id, id * 10L);
        }
        assertThat(table.size()).isEqualTo(4);
        assertThat(new int[] {table.idAt(0), table.idAt(1), table.idAt(2), table.idAt(3)})
                .containsExactly(0, 3, 4242, 9999);
        assertThat(table.valueAt(2)).isEqualTo(42_420L);
        assertThat(table.get(3, -1)).isEqualTo(30L);
        assertThat(table.get(4, -1)).isEqualTo(-1L);
    }

    @Test
    void aTableFullOfEveryIdStaysWithinItsBound() {
        IdLongTable longs = new IdLongTable(5);
        IdTable<String> names = new IdTable<>(5);
        for (int id = 4; id >= 0; id--) {
            longs.put(id, id);
            names.put(id, "r" + id);
        }
        assertThat(longs.size()).isEqualTo(5);
        assertThat(names.size()).isEqualTo(5);
        assertThat(names.get(2)).isEqualTo("r2");
        assertThat(names.get(7)).isNull();
        assertThatThrownBy(() -> longs.put(5, 1)).isInstanceOf(IllegalArgumentException.class)
                .hasMessage("id must be in 0..4, was 5");
        assertThatThrownBy(() -> names.put(-1, "x")).isInstanceOf(IllegalArgumentException.class)
                .hasMessage("id must be in 0..4, was -1");
    }
}
