package org.starl.runtime.util;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.HashMap;
import java.util.Map;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import org.starl.runtime.random.RandomSource;

class IdTablePropertyTest {
    /**
     * Whatever the ids and their order (a crowd of low ids that turns the table into an array by
     * id, then now and then a far one that may turn it back), the table answers as a map does.
     */
    @Property(tries = 300)
    void aTableAnswersAsAMapDoes(@ForAll long seed, @ForAll @IntRange(min = 1, max = 3000) int maxIds,
                                 @ForAll @IntRange(min = 0, max = 2000) int puts,
                                 @ForAll @IntRange(min = 0, max = 100) int farPercent) {
        RandomSource random = RandomSource.seeded(seed);
        int crowd = 1 + random.nextInt(Math.min(maxIds, 200));
        IdTable<String> table = new IdTable<>(maxIds);
        Map<Integer, String> expected = new HashMap<>();
        for (int i = 0; i < puts; i++) {
            int id = random.nextInt(100) < farPercent ? random.nextInt(maxIds) : random.nextInt(crowd);
            String value = "v" + i;
            table.put(id, value);
            expected.put(id, value);
            assertThat(table.size()).isEqualTo(expected.size());
            int probe = random.nextInt(maxIds + 2) - 1;
            assertThat(table.get(probe)).isEqualTo(expected.get(probe));
        }
        for (int id = -1; id <= maxIds; id++) {
            assertThat(table.get(id)).isEqualTo(expected.get(id));
        }
    }
}
