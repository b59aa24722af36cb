package org.starl.runtime.coord;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import org.starl.runtime.dsm.WriteSet;

class LockServiceTest {
    private static final String LOCK = "inc";
    private static final long STEP_MICROS = 20_000;
    private static final int ROUNDS = 5;

    /** Every live robot adds 1 to a shared counter {@link #ROUNDS} times, each time under the lock. */
    private static final class Incrementers {
        final Group group;
        final int[] done;
        int total;
        int holderToCrash = -1;

        Incrementers(Group group) {
            this.group = group;
            this.done = new int[group.size()];
        }

        void step() {
            for (int id = 0; id < group.size(); id++) {
                if (group.crashed[id] || done[id] >= ROUNDS) {
                    continue;
                }
                LockService locks = group.robots.get(id).locks();
                if (!locks.holds(LOCK)) {
                    locks.request(LOCK);
                    continue;
                }
                if (id == holderToCrash) {
                    group.crash(id);
                    holderToCrash = -1;
                    continue;
                }
                for (int other = 0; other < group.size(); other++) {
                    if (other != id && !group.crashed[other]) {
                        assertThat(group.robots.get(other).locks().holds(LOCK))
                                .as("robot %d holds the lock while robot %d does", other, id).isFalse();
                    }
                }
                long value = group.counters.get(id).get();
                assertThat(value).as("robot %d sees every earlier increment", id).isEqualTo(total);
                group.counters.get(id).set(value + 1);
                WriteSet writes = group.memories.get(id).publishPending();
                locks.release(LOCK, writes);
                done[id]++;
                total++;
            }
        }

        boolean allLiveDone() {
            for (int id = 0; id < group.size(); id++) {
                if (!group.crashed[id] && done[id] < ROUNDS) {
                    return false;
                }
            }
            return true;
        }

        long run(long limitMicros) {
            return group.runUntil(() -> {
                step();
                return allLiveDone();
            }, STEP_MICROS, limitMicros);
        }

        void assertCounterEverywhere() {
            assertThat(group.runUntil(() -> {
                for (int id = 0; id < group.size(); id++) {
                    if (!group.crashed[id] && group.counters.get(id).get() != total) {
                        return false;
                    }
                }
                return true;
            }, STEP_MICROS, 5_000_000)).isNotNegative();
        }
    }

    @Test
    void neverTwoHoldersAndEveryIncrementCountsUnderLossAndDuplication() {
        for (long seed = 0; seed < 20; seed++) {
            Group group = new Group(5, seed);
            group.start();
            Incrementers work = new Incrementers(group);
            assertThat(work.run(120_000_000)).as("seed %d", seed).isNotNegative();
            assertThat(work.total).isEqualTo(5 * ROUNDS);
            work.assertCounterEverywhere();
        }
    }

    @Test
    void requestsAreServedInArrivalOrderSoNobodyStarves() {
        Group group = new Group(4, 11);
        group.start();
        Incrementers work = new Incrementers(group);
        assertThat(work.run(120_000_000)).isNotNegative();
        // FIFO: while all keep asking, nobody gets a second turn before everyone had a first.
        for (int id = 0; id < group.size(); id++) {
            assertThat(work.done[id]).isEqualTo(ROUNDS);
            assertThat(group.robots.get(id).locks().acquisitions()).isBetween((long) ROUNDS, (long) ROUNDS + 2);
        }
    }

    @Test
    void aHolderThatCrashesLosesTheLockWhenItsLeaseExpires() {
        for (long seed = 0; seed < 10; seed++) {
            Group group = new Group(4, seed);
            group.start();
            Incrementers work = new Incrementers(group);
            work.holderToCrash = 2;
            assertThat(work.run(120_000_000)).as("seed %d", seed).isNotNegative();
            assertThat(group.crashed[2]).isTrue();
            work.assertCounterEverywhere();
        }
    }

    @Test
    void theLockManagerCrashingMidwayIsReplacedByTheNextLeader() {
        for (long seed = 0; seed < 10; seed++) {
            Group group = new Group(4, seed);
            group.start();
            Incrementers work = new Incrementers(group);
            group.runUntil(() -> {
                work.step();
                return work.total >= 6;
            }, STEP_MICROS, 60_000_000);
            group.crash(0);
            assertThat(work.run(120_000_000)).as("seed %d", seed).isNotNegative();
            work.assertCounterEverywhere();
        }
    }

    @Test
    void aRepeatedGrantAfterTheReleaseIsAnsweredWithTheReleaseNotTakenAgain() {
        Group group = new Group(2, 5, new org.starl.runtime.net.NetworkConditions(10, 0, 0, 1.0),
                CoordConfig.DEFAULT);
        group.start();
        Incrementers work = new Incrementers(group);
        assertThat(work.run(60_000_000)).isNotNegative();
        work.assertCounterEverywhere();
        assertThat(group.robots.get(1).locks().acquisitions()).isEqualTo(ROUNDS);
    }
}
