package org.starl.runtime.dsm;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.TreeMap;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import org.starl.runtime.random.RandomSource;

class ReplicatedVariablePropertyTest {
    /**
     * Whatever the writes, drops and lookups (a write of a new slot or a drop moves the positions
     * of the slots after it), each slot's value, stamp and position are what a sorted map of the
     * held slots says.
     */
    @Property(tries = 200)
    void slotsAnswerAsASortedMapDoes(@ForAll long seed, @ForAll @IntRange(min = 1, max = 400) int maxSlots,
                                     @ForAll @IntRange(min = 0, max = 1500) int writes,
                                     @ForAll @IntRange(min = 0, max = 30) int dropPercent) {
        RandomSource random = RandomSource.seeded(seed);
        ReplicatedVariable<Long> variable = new ReplicatedVariable<>("v", ValueType.INT, 0L, maxSlots) {
            @Override
            boolean isValidStamp(int slot, Stamp stamp) {
                return true;
            }
        };
        TreeMap<Integer, Long> held = new TreeMap<>();
        for (int i = 0; i < writes; i++) {
            int slot = random.nextInt(maxSlots);
            if (random.nextInt(100) < dropPercent) {
                variable.putAt(variable.positionOf(slot), slot, 0L, Stamp.INITIAL);
                held.remove(slot);
            } else {
                variable.putAt(variable.positionOf(slot), slot, (long) i, new Stamp(i + 1, slot));
                held.put(slot, (long) i);
            }
            for (int lookups = random.nextInt(2 * maxSlots); lookups > 0; lookups--) {
                int probe = random.nextInt(maxSlots);
                assertThat(variable.value(probe)).isEqualTo(held.getOrDefault(probe, 0L));
            }
            int probe = random.nextInt(maxSlots);
            int position = variable.positionOf(probe);
            int before = held.headMap(probe).size();
            assertThat(position).isEqualTo(held.containsKey(probe) ? before : -before - 1);
            assertThat(variable.stamp(probe)).isEqualTo(held.containsKey(probe)
                    ? new Stamp(held.get(probe) + 1, probe) : Stamp.INITIAL);
        }
        assertThat(variable.size()).isEqualTo(held.size());
        int position = 0;
        for (int slot : held.keySet()) {
            assertThat(variable.slotAt(position)).isEqualTo(slot);
            assertThat(variable.positionOf(slot)).isEqualTo(position);
            assertThat(variable.firstPositionAtOrAfter(slot)).isEqualTo(position);
            position++;
        }
    }
}
