package org.starl.runtime.program;

import java.util.ArrayList;
import java.util.List;
import java.util.function.Consumer;
import org.starl.runtime.dsm.SharedMemory;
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
 * <p>A run-time error in a guard or an effect stops the program: the failed effect's shared
 * writes are discarded, the error goes to the log and the trace, and every stop listener is
 * told, so that the controller can bring the robot to a safe stop.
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
        try {
            int count = 0;
            for (Block block : blocks) {
                chosen = block;
                if (block.guard().getAsBoolean()) {
                    enabled[count++] = block;
                }
            }
            if (count == 0) {
                idleIterations++;
                return;
            }
            idleIterations = 0;
            chosen = enabled[count == 1 ? 0 : choice.nextInt(count)];
            chosen.effect().run();
        } catch (RuntimeException | StackOverflowError e) {
            shared.discardPending();
            fail(chosen, e);
            return;
        }
        shared.publishPending();
        trace.block(clock.nowMicros(), chosen.name());
    }

    private void fail(Block block, Throwable error) {
        String where = block == null ? "program '" + program.name() + "'" : "block '" + block.name() + "'";
        stopReason = "program '" + program.name() + "' stopped: run-time error in " + where + ": " + describe(error);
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
