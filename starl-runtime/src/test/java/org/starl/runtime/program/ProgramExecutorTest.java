package org.starl.runtime.program;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.starl.runtime.dsm.DsmConfig;
import org.starl.runtime.dsm.MwVariable;
import org.starl.runtime.dsm.SharedMemory;
import org.starl.runtime.dsm.SwVariable;
import org.starl.runtime.dsm.ValueType;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.net.MessageChannel;
import org.starl.runtime.net.MessageKind;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.ManualClock;
import org.starl.runtime.trace.TraceSink;
import org.starl.runtime.vars.VariableHolder;

class ProgramExecutorTest {
    private static final long PERIOD_MICROS = 100_000;

    private final ManualClock clock = new ManualClock();
    private final List<String> trace = new ArrayList<>();
    private final List<byte[]> broadcasts = new ArrayList<>();
    private final TraceSink sink = new TraceSink() {
        @Override
        public void block(long t, String name) {
            trace.add("block@" + t + " " + name);
        }

        @Override
        public void log(long t, String text) {
            trace.add("log@" + t + " " + text);
        }

        @Override
        public void programStopped(long t, String reason) {
            trace.add("stopped@" + t);
        }
    };
    private final MessageChannel channel = new MessageChannel() {
        @Override
        public int selfId() {
            return 0;
        }

        @Override
        public void broadcast(MessageKind kind, byte[] payload) {
            broadcasts.add(payload);
        }

        @Override
        public void send(int peerId, MessageKind kind, byte[] payload) {
        }

        @Override
        public void subscribe(MessageKind kind, MessageHandler handler) {
        }
    };
    private final VariableHolder holder = new VariableHolder(clock, sink);
    private final SharedMemory shared = new SharedMemory(channel, 2, clock, RandomSource.seeded(1), sink, DsmConfig.DEFAULT);
    private final AppContext ctx = new AppContext(0, 2, clock, holder, shared, List.of(ItemPosition.of(1, 2)),
            Obstacles.NONE, RandomSource.seeded(2), sink);

    /** A program written by hand the way the compiler writes them. */
    private static final class Counter extends StarlProgram {
        long count;
        boolean sawOddInGuard;
        final SwVariable<Long> mine;
        final MwVariable<Long> total;

        Counter(AppContext ctx) {
            super(ctx);
            mine = ctx.shared().singleWriter("mine", ValueType.INT, 0L);
            total = ctx.shared().multiWriter("total", ValueType.INT, 0L);
        }

        @Override
        public String name() {
            return "counter";
        }

        @Override
        public List<Block> blocks() {
            return List.of(
                    Block.of("incA", () -> count < 6, () -> step()),
                    Block.of("incB", () -> count < 6, () -> step()),
                    Block.of("check", () -> {
                        sawOddInGuard |= count % 2 == 1;
                        return false;
                    }, () -> { }));
        }

        private void step() {
            count++;
            mine.set(0, count);
            total.set(count * 10);
            count++;
            mine.set(0, count);
        }
    }

    private ProgramExecutor executorFor(StarlProgram program, long seed) {
        return new ProgramExecutor(program, ctx, clock, shared, RandomSource.seeded(seed), sink, PERIOD_MICROS);
    }

    @Test
    void runsOneEnabledBlockPerPeriodAndIdlesWhenNoGuardHolds() {
        Counter program = new Counter(ctx);
        ProgramExecutor executor = executorFor(program, 3);
        executor.start();
        clock.advanceTo(PERIOD_MICROS * 5);
        assertThat(program.count).isEqualTo(6);
        assertThat(trace).hasSize(3).allMatch(line -> line.matches("block@(0|100000|200000) inc[AB]"));
        assertThat(executor.iterations()).isEqualTo(6);
        assertThat(executor.idleIterations()).isEqualTo(3);
    }

    @Test
    void guardsSeeTheStateBetweenEffectsNeverInTheMiddleOfOne() {
        Counter program = new Counter(ctx);
        executorFor(program, 3).start();
        clock.advanceTo(PERIOD_MICROS * 5);
        assertThat(program.sawOddInGuard).isFalse();
    }

    @Test
    void theSharedWritesOfOneEffectArePublishedAsOneUpdate() {
        executorFor(new Counter(ctx), 3).start();
        clock.advanceTo(PERIOD_MICROS * 5);
        assertThat(broadcasts).hasSize(3);
    }

    @Test
    void theChoiceAmongEnabledBlocksIsUniformAndSeeded() {
        Map<String, Integer> counts = new HashMap<>();
        for (long seed = 0; seed < 400; seed++) {
            trace.clear();
            ManualClock own = new ManualClock();
            VariableHolder ownHolder = new VariableHolder(own, sink);
            SharedMemory ownShared = new SharedMemory(channel, 2, own, RandomSource.seeded(1), sink, DsmConfig.DEFAULT);
            AppContext ownCtx = new AppContext(0, 2, own, ownHolder, ownShared, List.of(), Obstacles.NONE,
                    RandomSource.seeded(2), sink);
            ProgramExecutor executor = new ProgramExecutor(new Counter(ownCtx), ownCtx, own, ownShared,
                    RandomSource.seeded(seed), sink, PERIOD_MICROS);
            executor.start();
            own.advanceTo(0);
            counts.merge(trace.get(0), 1, Integer::sum);
        }
        assertThat(counts.get("block@0 incA")).isBetween(160, 240);
        assertThat(counts.get("block@0 incB")).isBetween(160, 240);

        List<String> first = runOnce(42);
        assertThat(runOnce(42)).isEqualTo(first);
    }

    private List<String> runOnce(long seed) {
        trace.clear();
        ManualClock own = new ManualClock();
        VariableHolder ownHolder = new VariableHolder(own, sink);
        SharedMemory ownShared = new SharedMemory(channel, 2, own, RandomSource.seeded(1), sink, DsmConfig.DEFAULT);
        AppContext ownCtx = new AppContext(0, 2, own, ownHolder, ownShared, List.of(), Obstacles.NONE,
                RandomSource.seeded(2), sink);
        new ProgramExecutor(new Counter(ownCtx), ownCtx, own, ownShared, RandomSource.seeded(seed), sink, PERIOD_MICROS)
                .start();
        own.advanceTo(PERIOD_MICROS * 3);
        return List.copyOf(trace);
    }

    /** A program whose second block writes another robot's slot after writing its own. */
    private static final class Trespasser extends StarlProgram {
        final SwVariable<Long> slot;
        int phase;

        Trespasser(AppContext ctx) {
            super(ctx);
            slot = ctx.shared().singleWriter("slot", ValueType.INT, 0L);
        }

        @Override
        public String name() {
            return "trespasser";
        }

        @Override
        public List<Block> blocks() {
            return List.of(
                    Block.of("first", () -> phase == 0, () -> phase = 1),
                    Block.of("second", () -> phase == 1, () -> {
                        slot.set(0, 5L);
                        slot.set(1, 7L);
                    }),
                    Block.of("never", () -> phase == 1, () -> phase = 1));
        }
    }

    @Test
    void aRunTimeErrorStopsTheProgramDiscardsItsWritesAndTellsTheListeners() {
        Trespasser program = new Trespasser(ctx);
        ProgramExecutor executor = new ProgramExecutor(program, ctx, clock, shared, RandomSource.seeded(0), sink,
                PERIOD_MICROS);
        List<String> told = new ArrayList<>();
        executor.onStopped(told::add);
        // Guards that hold in phase 1: "second" and "never"; run until "second" was chosen.
        executor.start();
        clock.advanceTo(PERIOD_MICROS * 50);
        assertThat(executor.isStopped()).isTrue();
        assertThat(executor.stopReason()).isEqualTo("program 'trespasser' stopped: run-time error in block 'second': "
                + "robot 0 cannot write slot[1]: a sharedsw slot is written only by its owner, "
                + "so this robot may write slot[0] alone");
        assertThat(told).containsExactly(executor.stopReason());
        assertThat(program.slot.get(0)).isZero();
        assertThat(broadcasts).isEmpty();
        long stoppedAt = stoppedAt(trace);
        assertThat(trace).contains("log@" + stoppedAt + " " + executor.stopReason())
                .doesNotContain("block@" + stoppedAt + " second");
        long blocksAfterStop = trace.stream().filter(line -> line.startsWith("block@")
                && Long.parseLong(line.substring(6, line.indexOf(' '))) >= stoppedAt).count();
        assertThat(blocksAfterStop).isZero();
    }

    private static long stoppedAt(List<String> trace) {
        return trace.stream().filter(line -> line.startsWith("stopped@"))
                .mapToLong(line -> Long.parseLong(line.substring(8))).findFirst().orElseThrow();
    }

    @Test
    void getTimeIsFrozenDuringAnIterationAndCountsFromTheProgramStart() {
        clock.advanceTo(1_000_000);
        AppContext late = new AppContext(0, 2, clock, new VariableHolder(clock, sink), shared, List.of(),
                Obstacles.NONE, RandomSource.seeded(2), sink);
        List<Double> times = new ArrayList<>();
        StarlProgram program = new StarlProgram(late) {
            @Override
            public String name() {
                return "timer";
            }

            @Override
            public List<Block> blocks() {
                return List.of(Block.of("tick", () -> true, () -> {
                    times.add(ctx.getTime());
                    clock.advanceTo(clock.nowMicros() + 1);
                    times.add(ctx.getTime());
                }));
            }
        };
        new ProgramExecutor(program, late, clock, shared, RandomSource.seeded(0), sink, PERIOD_MICROS).iterate();
        assertThat(times).containsExactly(0.0, 0.0);
    }

    @Test
    void builtInsReachTheVariableHolder() {
        ctx.doReachAvoid(ItemPosition.of(5, 6));
        assertThat(ctx.active()).isTrue();
        assertThat(ctx.done()).isFalse();
        assertThat(holder.targetPos()).isEqualTo(ItemPosition.of(5, 6));
        assertThat(ctx.getInput()).containsExactly(ItemPosition.of(1, 2));
        assertThat(ctx.getId()).isZero();
        assertThat(ctx.numBots()).isEqualTo(2);
    }
}
