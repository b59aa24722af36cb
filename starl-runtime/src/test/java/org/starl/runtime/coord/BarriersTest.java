package org.starl.runtime.coord;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;
import org.starl.runtime.random.RandomSource;

class BarriersTest {
    private static final long STEP_MICROS = 10_000;
    private static final int LEVELS = 6;

    /** Each robot works a random while before each barrier, then waits at it. */
    private static final class Walkers {
        final Group group;
        final long[] level;
        final long[] reachedTruly;
        final long[] readyAtMicros;
        final RandomSource random;

        Walkers(Group group, long seed) {
            this.group = group;
            this.level = new long[group.size()];
            this.reachedTruly = new long[group.size()];
            this.readyAtMicros = new long[group.size()];
            this.random = RandomSource.seeded(seed);
        }

        void step() {
            long now = group.clock.nowMicros();
            for (int id = 0; id < group.size(); id++) {
                if (group.crashed[id] || level[id] >= LEVELS || now < readyAtMicros[id]) {
                    continue;
                }
                long k = level[id] + 1;
                reachedTruly[id] = k;
                if (group.robots.get(id).barriers().barrier(k)) {
                    // Safety: nobody passes k before every live robot reached it.
                    for (int other = 0; other < group.size(); other++) {
                        if (!group.crashed[other]) {
                            assertThat(reachedTruly[other]).as("robot %d passing %d sees robot %d", id, k, other)
                                    .isGreaterThanOrEqualTo(k);
                        }
                    }
                    level[id] = k;
                    readyAtMicros[id] = now + random.nextInt(500_000);
                }
            }
        }

        boolean allLiveDone() {
            for (int id = 0; id < group.size(); id++) {
                if (!group.crashed[id] && level[id] < LEVELS) {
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
    }

    @Test
    void nobodyPassesABarrierBeforeEveryLiveRobotReachedItAndAllFinish() {
        for (long seed = 0; seed < 20; seed++) {
            Group group = new Group(5, seed);
            group.start();
            Walkers walkers = new Walkers(group, seed);
            assertThat(walkers.run(30_000_000)).as("seed %d", seed).isNotNegative();
        }
    }

    @Test
    void aCrashedRobotIsDroppedFromTheBarrier() {
        for (long seed = 0; seed < 10; seed++) {
            Group group = new Group(4, seed);
            group.start();
            Walkers walkers = new Walkers(group, seed);
            group.runUntil(() -> {
                walkers.step();
                return walkers.level[2] >= 2;
            }, STEP_MICROS, 20_000_000);
            group.crash(2);
            assertThat(walkers.run(30_000_000)).as("seed %d", seed).isNotNegative();
        }
    }

    @Test
    void barrierNumbersMustBePositive() {
        Group group = new Group(2, 1);
        assertThatThrownBy(() -> group.robots.get(0).barriers().barrier(0))
                .isInstanceOf(IllegalArgumentException.class);
    }
}
