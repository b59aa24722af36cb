package org.starl.runtime.coord;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import org.starl.runtime.dsm.WriteSet;

/** {@link Coordination#pendingWork()}: what a robot still waits for from the group, service by service. */
class PendingWorkTest {
    private static final long STEP_MICROS = 10_000;
    private static final long LIMIT_MICROS = 20_000_000;
    private static final long TIMEOUT_MICROS = CoordConfig.DEFAULT.suspectTimeoutMicros();

    private static PendingWork pending(Group group, int id) {
        return group.robots.get(id).pendingWork();
    }

    /** Runs until the detectors have settled: from then on only what the robots ask for is pending. */
    private static Group settledGroup(int size, long seed) {
        Group group = new Group(size, seed);
        group.start();
        group.clock.advanceBy(TIMEOUT_MICROS);
        return group;
    }

    @Test
    void servicesNotStartedWaitForNothing() {
        Group group = new Group(3, 1);
        assertThat(group.robots.get(0).running()).isFalse();
        assertThat(pending(group, 0)).isEqualTo(PendingWork.NONE);
        assertThat(pending(group, 0).any()).isFalse();
    }

    @Test
    void theElectionIsPendingUntilTheDetectorSettles() {
        Group group = new Group(3, 2);
        group.start();
        assertThat(group.robots.get(1).running()).isTrue();
        assertThat(pending(group, 1)).isEqualTo(new PendingWork(0, 0, 0, true));
        group.clock.advanceBy(TIMEOUT_MICROS - STEP_MICROS);
        assertThat(pending(group, 1).electionSettling()).isTrue();
        assertThat(group.robots.get(1).election().leader()).isEqualTo(-1);
        group.clock.advanceBy(STEP_MICROS);
        assertThat(pending(group, 1)).isEqualTo(PendingWork.NONE);
        assertThat(group.robots.get(1).election().peekLeader()).isEqualTo(group.robots.get(1).election().leader())
                .isZero();
        group.robots.get(1).stop();
        assertThat(group.robots.get(1).running()).isFalse();
    }

    @Test
    void aProposalIsPendingUntilThisRobotLearnsTheDecision() {
        Group group = settledGroup(4, 3);
        SetConsensus proposer = group.robots.get(2).consensus();
        proposer.propose(7, 70);
        assertThat(pending(group, 2).undecidedKeys()).isEqualTo(1);
        assertThat(pending(group, 2).any()).isTrue();
        assertThat(group.runUntil(() -> {
            // Pending exactly while undecided here.
            assertThat(pending(group, 2).undecidedKeys()).isEqualTo(proposer.decided(7) ? 0 : 1);
            for (int id = 0; id < group.size(); id++) {
                if (!group.robots.get(id).consensus().decided(7)) {
                    return false;
                }
            }
            return true;
        }, STEP_MICROS, LIMIT_MICROS)).isNotNegative();
        for (int id = 0; id < group.size(); id++) {
            assertThat(pending(group, id)).as("robot %d", id).isEqualTo(PendingWork.NONE);
        }
    }

    @Test
    void aProposalStaysPendingWhileTheLeaderItWasSentToIsDeadAndEndsWithTheNewLeader() {
        Group group = settledGroup(4, 4);
        group.crash(0);
        group.robots.get(3).consensus().propose(1, 31);
        // Robot 0 is still trusted for a timeout: nobody leads who could decide.
        group.clock.advanceBy(TIMEOUT_MICROS / 2);
        assertThat(group.robots.get(3).consensus().decided(1)).isFalse();
        assertThat(pending(group, 3).undecidedKeys()).isEqualTo(1);
        assertThat(group.runUntil(() -> group.robots.get(3).consensus().decided(1), STEP_MICROS, LIMIT_MICROS))
                .isNotNegative();
        assertThat(group.robots.get(3).consensus().decision(1)).isEqualTo(31);
        assertThat(pending(group, 3)).isEqualTo(PendingWork.NONE);
    }

    @Test
    void aBarrierIsPendingWhileSomeTrustedRobotHasNotReachedIt() {
        Group group = settledGroup(3, 5);
        Barriers first = group.robots.get(0).barriers();
        assertThat(first.barrier(1)).isFalse();
        assertThat(pending(group, 0).waitingAtBarrier()).isEqualTo(1);
        assertThat(pending(group, 1).waitingAtBarrier()).as("robot 1 has not called barrier(1)").isZero();
        group.robots.get(1).barriers().barrier(1);
        group.robots.get(2).barriers().barrier(1);
        // Once every report is in, robot 0 no longer waits, even before its program asks again.
        assertThat(group.runUntil(() -> pending(group, 0).waitingAtBarrier() == 0, STEP_MICROS, LIMIT_MICROS))
                .isNotNegative();
        assertThat(first.barrier(1)).isTrue();
        assertThat(pending(group, 0)).isEqualTo(PendingWork.NONE);
        // The next barrier is pending again, until a crashed robot is dropped from it.
        assertThat(first.barrier(2)).isFalse();
        group.robots.get(1).barriers().barrier(2);
        group.crash(2);
        assertThat(pending(group, 0).waitingAtBarrier()).isEqualTo(2);
        long waited = group.runUntil(() -> pending(group, 0).waitingAtBarrier() == 0, STEP_MICROS, LIMIT_MICROS);
        assertThat(waited).isPositive().isLessThanOrEqualTo(TIMEOUT_MICROS + 2 * STEP_MICROS);
        assertThat(first.barrier(2)).isTrue();
    }

    @Test
    void aLockIsPendingFromItsRequestToItsRelease() {
        Group group = settledGroup(3, 6);
        LockService locks = group.robots.get(1).locks();
        locks.request("a");
        locks.request("b");
        assertThat(pending(group, 1).wantedLocks()).isEqualTo(2);
        assertThat(group.runUntil(() -> locks.holds("a"), STEP_MICROS, LIMIT_MICROS)).isNotNegative();
        assertThat(pending(group, 1).wantedLocks()).as("held, not yet released").isEqualTo(2);
        locks.release("a", WriteSet.NONE);
        assertThat(pending(group, 1).wantedLocks()).isEqualTo(1);
        assertThat(group.runUntil(() -> locks.holds("b"), STEP_MICROS, LIMIT_MICROS)).isNotNegative();
        locks.release("b", WriteSet.NONE);
        assertThat(pending(group, 1)).isEqualTo(PendingWork.NONE);
        assertThat(pending(group, 0)).as("the manager waits for nothing").isEqualTo(PendingWork.NONE);
    }
}
