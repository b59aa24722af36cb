package org.starl.runtime.coord;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.api.Test;

class LeaderElectionTest {
    private static final long STEP_MICROS = 10_000;
    /** Timeout plus a few heartbeat periods: the bound within which the group must agree. */
    private static final long BOUND_MICROS = CoordConfig.DEFAULT.suspectTimeoutMicros() + 500_000;

    @Test
    void leaderIsUnknownUntilTheDetectorSettles() {
        Group group = new Group(3, 1);
        group.start();
        assertThat(group.robots.get(1).election().leader()).isEqualTo(-1);
        group.clock.advanceBy(CoordConfig.DEFAULT.suspectTimeoutMicros() / 2);
        assertThat(group.robots.get(1).election().leader()).isEqualTo(-1);
    }

    @Test
    void everyLiveRobotAgreesOnTheLowestIdAndStaysAgreedUnderLoss() {
        for (long seed = 0; seed < 20; seed++) {
            Group group = new Group(5, seed);
            group.start();
            assertThat(group.runUntil(() -> group.agreedLeader() == 0, STEP_MICROS, BOUND_MICROS))
                    .as("seed %d", seed).isNotNegative();
            // Safety: once agreed, no live robot names another leader while nothing fails.
            for (int i = 0; i < 1000; i++) {
                group.clock.advanceBy(STEP_MICROS);
                assertThat(group.agreedLeader()).as("seed %d at %d", seed, group.clock.nowMicros()).isZero();
            }
        }
    }

    @Test
    void aCrashedLeaderIsReplacedWithinTheTimeout() {
        for (long seed = 0; seed < 20; seed++) {
            Group group = new Group(5, seed);
            group.start();
            group.runUntil(() -> group.agreedLeader() == 0, STEP_MICROS, BOUND_MICROS);
            group.crash(0);
            long took = group.runUntil(() -> group.agreedLeader() == 1, STEP_MICROS, BOUND_MICROS);
            assertThat(took).as("seed %d", seed).isNotNegative().isGreaterThan(
                    CoordConfig.DEFAULT.suspectTimeoutMicros() - CoordConfig.DEFAULT.heartbeatPeriodMicros() * 2);
            group.crash(1);
            assertThat(group.runUntil(() -> group.agreedLeader() == 2, STEP_MICROS, BOUND_MICROS))
                    .as("seed %d", seed).isNotNegative();
        }
    }

    @Test
    void aPartitionedLeaderIsReplacedAndTakesOverAgainWhenThePartitionHeals() {
        Group group = new Group(4, 7);
        group.start();
        group.runUntil(() -> group.agreedLeader() == 0, STEP_MICROS, BOUND_MICROS);
        group.network.partition(List.of(List.of(0), List.of(1, 2, 3)));
        assertThat(group.runUntil(() -> group.robots.get(1).election().leader() == 1
                && group.robots.get(2).election().leader() == 1
                && group.robots.get(3).election().leader() == 1, STEP_MICROS, BOUND_MICROS)).isNotNegative();
        assertThat(group.robots.get(0).election().leader()).isZero();
        group.network.heal();
        assertThat(group.runUntil(() -> group.agreedLeader() == 0, STEP_MICROS, BOUND_MICROS)).isNotNegative();
        assertThat(group.robots.get(2).election().epoch()).isGreaterThanOrEqualTo(3);
    }

    @Test
    void aSuspectedPeerIsTrustedAgainWhenItsHeartbeatsReturn() {
        Group group = new Group(2, 3, Group.LOSSY, CoordConfig.DEFAULT);
        group.start();
        group.runUntil(() -> group.robots.get(0).detector().trusts(1), STEP_MICROS, BOUND_MICROS);
        group.network.partition(List.of(List.of(0), List.of(1)));
        assertThat(group.runUntil(() -> !group.robots.get(0).detector().trusts(1), STEP_MICROS, BOUND_MICROS))
                .isNotNegative();
        group.network.heal();
        assertThat(group.runUntil(() -> group.robots.get(0).detector().trusts(1), STEP_MICROS, BOUND_MICROS))
                .isNotNegative();
    }
}
