package org.starl.runtime.program;

import java.util.ArrayList;
import java.util.List;
import java.util.function.Consumer;
import org.starl.runtime.coord.LockService;
import org.starl.runtime.dsm.SharedMemory;
import org.starl.runtime.dsm.WriteSet;
import org.starl.runtime.error.StarlRuntimeError;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.Clock;
import org.starl.runtime.trace.TraceSink;
import org.starl.runtime.util.Lists;

/**
 * Runs a {@link StarlProgram} as SEMANTICS §1 says. Every {@code programPeriod} one
 * iteration: it freezes the program's time, evaluates every guard (nothing else runs on the
 * robot's clock meanwhile, so all guards see one snapshot), runs the effect of one enabled
 * block chosen uniformly by the robot's seeded random source, and publishes the shared
 * variables that effect wrote as one update.
 *
 * <p>An {@code atomic} block runs as docs/language.md says, without ever blocking the clock: when
 * its guard holds, the executor requests the block's lock; in an iteration in which the lock
 * is held, the guard is evaluated again with the others, and if it still holds the effect runs
 * (before any other block, so that the lock is held as briefly as possible), its writes are
 * published and the lock is released with them; if it no longer holds the lock is released
 * unused. Waiting for a lock does not count as idle.
 *
 * <p>A run-time error in a guard or an effect stops the program: the failed effect's shared
 * writes are discarded, the error goes to the log and the trace, and every stop listener is
 * told, so that the controller can bring the robot to a safe stop. The reason names the
 * block and, for a compiled StarL program, the source line that failed
 * ({@code run-time error at boom.starl:17 in block 'boom': ...}).
 */
public final class ProgramExecutor {
    private final StarlProgram program;
    private final AppContext ctx;
    private final Clock clock;
    private final SharedMemory shared;
    private final RandomSource choice;
    private final TraceSink trace;
    private final long periodMicros;
    private final List<Block> blocks;
    private final List<Consumer<String>> stopListeners = new ArrayList<>();
    private final Block[] enabled;
    private final LockService locks;

    private Clock.TaskHandle loop;
    private boolean stopped;
    private String stopReason;
    private long iterations;
    private long idleIterations;

    /**
     * An executor for {@code program}, whose built-ins are {@code ctx}.
     *
     * @param choice       picks among enabled blocks: the robot's seeded source, or one split from it
     * @param periodMicros time between iterations (the platform's program period)
     */
    public ProgramExecutor(StarlProgram program, AppContext ctx, Clock clock, SharedMemory shared,
                           RandomSource choice, TraceSink trace, long periodMicros) {
        if (periodMicros <= 0) {
            throw new IllegalArgumentException("periodMicros must be positive, was " + periodMicros);
        }
        this.program = program;
        this.ctx = ctx;
        this.clock = clock;
        this.shared = shared;
        this.choice = choice;
        this.trace = trace;
        this.periodMicros = periodMicros;
        this.blocks = Lists.copyOf(program.blocks());
        this.enabled = new Block[blocks.size()];
        this.locks = ctx.coordination() == null ? null : ctx.coordination().locks();
        for (Block block : blocks) {
            if (block.atomic() && locks == null) {
                throw new IllegalArgumentException("atomic block '" + block.name()
                        + "' needs a context with the coordination services");
            }
        }
    }

    /** True if the program has an atomic block. */
    public boolean hasAtomicBlocks() {
        for (Block block : blocks) {
            if (block.atomic()) {
                return true;
            }
        }
        return false;
    }

    /** Called with the reason when the program stops because of a run-time error. */
    public void onStopped(Consumer<String> listener) {
        stopListeners.add(listener);
    }

    /** Starts the loop: the first iteration now, then one every period. */
    public void start() {
        if (loop == null && !stopped) {
            loop = clock.schedulePeriodic(0, periodMicros, this::iterate);
        }
    }

    /** Stops the loop without error (the robot is shutting down). */
    public void halt() {
        if (loop != null) {
            loop.cancel();
        }
        stopped = true;
    }

    /**
     * Stops the loop for good because the robot itself is stopped ({@code starl run} interrupted,
     * the phone's stop): as {@link #halt()}, and the trace records the program's stop with
     * {@code reason}, so that a checker judges the last call only up to here. Nothing is recorded
     * if the program had stopped already.
     */
    public void stopRobot(String reason) {
        boolean running = !stopped;
        halt();
        if (running) {
            trace.programStopped(clock.nowMicros(), "the robot was stopped: " + reason);
        }
    }

    /** True once the program stopped, by an error or by {@link #halt()}. */
    public boolean isStopped() {
        return stopped;
    }

    /** Why the program stopped with an error; null if it did not. */
    public String stopReason() {
        return stopReason;
    }

    /** Iterations run so far. */
    public long iterations() {
        return iterations;
    }

    /** Iterations in a row, up to now, in which no guard held. */
    public long idleIterations() {
        return idleIterations;
    }

    /** One iteration of the loop. Public so that a host may also drive it step by step. */
    public void iterate() {
        if (stopped) {
            return;
        }
        iterations++;
        ctx.beginIteration();
        Block chosen = null;
        Block granted = null;
        try {
            int count = 0;
            for (Block block : blocks) {
                chosen = block;
                boolean holds = block.guard().getAsBoolean();
                if (block.atomic()) {
                    granted = atomicStep(block, holds, granted);
                } else if (holds) {
                    enabled[count++] = block;
                }
            }
            if (granted != null) {
                chosen = granted;
                granted.effect().run();
            } else if (count == 0) {
                if (locks == null || !locks.wantsAny()) {
                    idleIterations++;
                }
                return;
            } else {
                chosen = enabled[count == 1 ? 0 : choice.nextInt(count)];
                chosen.effect().run();
            }
            idleIterations = 0;
        } catch (RuntimeException | StackOverflowError e) {
            shared.discardPending();
            if (granted != null) {
                locks.release(granted.name(), WriteSet.NONE);
            }
            fail(chosen, e);
            return;
        }
        if (granted != null) {
            locks.release(granted.name(), shared.publishPending());
        } else {
            shared.publishPending();
        }
        trace.block(clock.nowMicros(), chosen.name());
    }

    /**
     * One atomic block's part of an iteration: request its lock when the guard holds; once held,
     * return it as the block to run (the first such block wins), or release it if the guard no
     * longer holds.
     */
    private Block atomicStep(Block block, boolean guardHolds, Block granted) {
        if (locks.holds(block.name())) {
            if (!guardHolds) {
                locks.release(block.name(), WriteSet.NONE);
                return granted;
            }
            return granted == null ? block : granted;
        }
        if (guardHolds) {
            locks.request(block.name());
        }
        return granted;
    }

    private void fail(Block block, Throwable error) {
        String where = block == null ? "program '" + program.name() + "'" : "block '" + block.name() + "'";
        String line = SourceLine.of(error, program.getClass());
        stopReason = "program '" + program.name() + "' stopped: run-time error " + (line == null ? "" : "at " + line + " ")
                + "in " + where + ": " + describe(error);
        halt();
        long now = clock.nowMicros();
        trace.log(now, stopReason);
        trace.programStopped(now, stopReason);
        for (Consumer<String> listener : stopListeners) {
            listener.accept(stopReason);
        }
    }

    private static String describe(Throwable error) {
        if (error instanceof StarlRuntimeError) {
            return error.getMessage();
        }
        if (error instanceof StackOverflowError) {
            return "recursion too deep (stack overflow)";
        }
        if (error instanceof ArithmeticException) {
            return "arithmetic error: " + error.getMessage();
        }
        String message = error.getMessage();
        return error.getClass().getSimpleName() + (message == null ? "" : ": " + message);
    }
}
