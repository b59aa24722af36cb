package org.starl.runtime.coord;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.starl.runtime.dsm.MwVariable;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.program.AppContext;
import org.starl.runtime.program.Block;
import org.starl.runtime.program.ProgramExecutor;
import org.starl.runtime.program.StarlProgram;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.ManualClock;
import org.starl.runtime.trace.TraceSink;
import org.starl.runtime.vars.VariableHolder;

/** The executor's request / re-check / run / release sequence for atomic blocks. */
class AtomicBlockExecutionTest {
    private static final long PERIOD_MICROS = 50_000;

    /** Adds 1 to the shared counter under the lock while {@code mine < 2} and {@code enabled}. */
    private static final class Adder extends StarlProgram {
        int mine;
        boolean enabled = true;
        int effects;
        private final MwVariable<Long> counter;

        Adder(AppContext ctx, MwVariable<Long> counter) {
            super(ctx);
            this.counter = counter;
        }

        @Override
        public String name() {
            return "adder";
        }

        @Override
        public List<Block> blocks() {
            return List.of(new Block("add", () -> enabled && mine < 2, () -> {
                counter.set(counter.get() + 1);
                mine++;
                effects++;
            }, true));
        }
    }

    private record Robot(Adder program, ProgramExecutor executor, Coordination coordination) {
    }

    private static List<Robot> robots(Group group) {
        List<Robot> robots = new ArrayList<>();
        for (int id = 0; id < group.size(); id++) {
            AppContext ctx = new AppContext(id, group.size(), group.clock, new VariableHolder(group.clock, TraceSink.NONE),
                    group.memories.get(id), List.of(), Obstacles.NONE, RandomSource.seeded(id), TraceSink.NONE,
                    group.robots.get(id));
            Adder program = new Adder(ctx, group.counters.get(id));
            ProgramExecutor executor = new ProgramExecutor(program, ctx, group.clock, group.memories.get(id),
                    RandomSource.seeded(id), TraceSink.NONE, PERIOD_MICROS);
            robots.add(new Robot(program, executor, group.robots.get(id)));
        }
        return robots;
    }

    @Test
    void everyEffectRunsUnderTheLockAndWaitingIsNotIdle() {
        Group group = new Group(3, 9);
        group.start();
        List<Robot> robots = robots(group);
        robots.forEach(robot -> robot.executor().start());
        group.clock.advanceBy(500_000);
        // The lock cannot be granted before the election settles: everyone waits, nobody is idle.
        for (Robot robot : robots) {
            assertThat(robot.program().effects).isZero();
            assertThat(robot.executor().idleIterations()).isZero();
            assertThat(robot.coordination().locks().wants("add")).isTrue();
        }
        assertThat(group.runUntil(() -> robots.stream().allMatch(robot -> robot.program().mine == 2), 10_000,
                60_000_000)).isNotNegative();
        assertThat(group.runUntil(() -> group.counters.stream().allMatch(counter -> counter.get() == 6), 10_000,
                5_000_000)).isNotNegative();
        for (Robot robot : robots) {
            assertThat(robot.coordination().locks().acquisitions()).isEqualTo(2);
            assertThat(robot.coordination().locks().wants("add")).isFalse();
        }
        group.clock.advanceBy(4 * PERIOD_MICROS);
        assertThat(robots.get(0).executor().idleIterations()).isGreaterThanOrEqualTo(2);
    }

    @Test
    void aGuardThatNoLongerHoldsWhenTheLockArrivesReleasesItUnused() {
        Group group = new Group(2, 4);
        group.start();
        List<Robot> robots = robots(group);
        robots.get(1).executor().start();
        group.clock.advanceBy(100_000);
        assertThat(robots.get(1).coordination().locks().wants("add")).isTrue();
        robots.get(1).program().enabled = false;
        assertThat(group.runUntil(() -> !robots.get(1).coordination().locks().wants("add"), 10_000, 20_000_000))
                .isNotNegative();
        assertThat(robots.get(1).program().effects).isZero();
        assertThat(robots.get(1).coordination().locks().acquisitions()).isEqualTo(1);
    }

    @Test
    void anAtomicBlockNeedsTheCoordinationServices() {
        ManualClock clock = new ManualClock();
        Group group = new Group(2, 1);
        AppContext bare = new AppContext(0, 2, clock, new VariableHolder(clock, TraceSink.NONE), group.memories.get(0),
                List.of(), Obstacles.NONE, RandomSource.seeded(0), TraceSink.NONE);
        assertThatThrownBy(() -> new ProgramExecutor(new Adder(bare, group.counters.get(0)), bare, clock, group.memories.get(0),
                RandomSource.seeded(0), TraceSink.NONE, PERIOD_MICROS)).isInstanceOf(IllegalArgumentException.class);
    }
}
