package org.starl.runtime.coord;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Test;

class SetConsensusTest {
    private static final long STEP_MICROS = 10_000;
    private static final long LIMIT_MICROS = 30_000_000;

    private static boolean allLiveDecided(Group group, long key) {
        for (int id = 0; id < group.size(); id++) {
            if (!group.crashed[id] && !group.robots.get(id).consensus().decided(key)) {
                return false;
            }
        }
        return true;
    }

    /** Safety: one value per key among every robot that decided (crashed ones included), and it was proposed. */
    private static void assertAgreement(Group group, long key, Set<Long> proposed) {
        Long value = null;
        for (int id = 0; id < group.size(); id++) {
            SetConsensus consensus = group.robots.get(id).consensus();
            if (consensus.decided(key)) {
                if (value == null) {
                    value = consensus.decision(key);
                }
                assertThat(consensus.decision(key)).as("robot %d on key %d", id, key).isEqualTo(value);
            }
        }
        if (value != null) {
            assertThat(proposed).contains(value);
        }
    }

    @Test
    void everyRobotDecidesTheSameProposedValueUnderLoss() {
        for (long seed = 0; seed < 20; seed++) {
            Group group = new Group(5, seed);
            group.start();
            Set<Long> proposed = new HashSet<>();
            for (int id = 0; id < group.size(); id++) {
                long value = 100 + id * 7 + seed;
                proposed.add(value);
                group.robots.get(id).consensus().propose(1, value);
                group.robots.get(id).consensus().propose(2, -value);
            }
            assertThat(group.runUntil(() -> {
                assertAgreement(group, 1, proposed);
                return allLiveDecided(group, 1) && allLiveDecided(group, 2);
            }, STEP_MICROS, LIMIT_MICROS)).as("seed %d", seed).isNotNegative();
            assertAgreement(group, 1, proposed);
            Set<Long> negated = new HashSet<>();
            proposed.forEach(v -> negated.add(-v));
            assertAgreement(group, 2, negated);
        }
    }

    @Test
    void aRobotThatCrashesBeforeProposingDoesNotBlockTheOthers() {
        for (long seed = 0; seed < 10; seed++) {
            Group group = new Group(4, seed);
            group.start();
            group.crash(3);
            Set<Long> proposed = Set.of(10L, 11L, 12L);
            group.clock.advanceBy(500_000);
            for (int id = 0; id < 3; id++) {
                group.robots.get(id).consensus().propose(5, 10 + id);
            }
            assertThat(group.runUntil(() -> allLiveDecided(group, 5), STEP_MICROS, LIMIT_MICROS))
                    .as("seed %d", seed).isNotNegative();
            assertAgreement(group, 5, proposed);
        }
    }

    @Test
    void theLeaderCrashingMidwayKeepsTheDecisionUnique() {
        for (long seed = 0; seed < 20; seed++) {
            Group group = new Group(5, seed);
            group.start();
            group.runUntil(() -> group.agreedLeader() == 0, STEP_MICROS, LIMIT_MICROS);
            Set<Long> proposed = new HashSet<>();
            for (int id = 0; id < group.size(); id++) {
                proposed.add(50L + id);
                group.robots.get(id).consensus().propose(9, 50 + id);
            }
            // Crash the leader a seed-dependent moment into the protocol: before, during or after deciding.
            group.clock.advanceBy(seed * 15_000);
            group.crash(0);
            assertThat(group.runUntil(() -> {
                assertAgreement(group, 9, proposed);
                return allLiveDecided(group, 9);
            }, STEP_MICROS, LIMIT_MICROS)).as("seed %d", seed).isNotNegative();
            assertAgreement(group, 9, proposed);
        }
    }

    @Test
    void aPartitionedRobotLearnsTheDecisionWhenThePartitionHeals() {
        Group group = new Group(3, 4);
        group.start();
        group.runUntil(() -> group.agreedLeader() == 0, STEP_MICROS, LIMIT_MICROS);
        group.network.partition(List.of(List.of(0, 1), List.of(2)));
        group.robots.get(0).consensus().propose(3, 30);
        group.robots.get(1).consensus().propose(3, 31);
        assertThat(group.runUntil(() -> group.robots.get(0).consensus().decided(3)
                && group.robots.get(1).consensus().decided(3), STEP_MICROS, LIMIT_MICROS)).isNotNegative();
        group.network.heal();
        // Alone, robot 2 leads itself and would decide its own value (the price of tolerating
        // numBots()-1 crashes); once it trusts robot 0 again it learns the group's decision.
        assertThat(group.runUntil(() -> group.robots.get(2).election().leader() == 0, STEP_MICROS, LIMIT_MICROS))
                .isNotNegative();
        group.robots.get(2).consensus().propose(3, 32);
        assertThat(group.runUntil(() -> allLiveDecided(group, 3), STEP_MICROS, LIMIT_MICROS)).isNotNegative();
        assertAgreement(group, 3, Set.of(30L, 31L));
    }
}
