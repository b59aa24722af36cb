package org.starl.cli;

import java.io.PrintWriter;
import java.util.Locale;
import org.starl.runtime.time.WallClock;
import org.starl.sweep.falsify.FalsifyRun;
import org.starl.sweep.falsify.Falsifier;

/**
 * The progress of {@code starl falsify} on stderr: runs done of the budget and the best objective
 * so far. On a terminal the line redraws in place (at most five times a second); otherwise (a
 * log, CI) it is written as a line of its own every {@link #LOG_INTERVAL_S} seconds.
 */
final class FalsifyProgress implements Falsifier.Listener, AutoCloseable {
    /** How often the line is written when stderr is no terminal, s. */
    static final double LOG_INTERVAL_S = 10;
    private static final double TERMINAL_INTERVAL_S = 0.2;

    private final PrintWriter err;
    private final boolean terminal;
    private final int budget;
    private final long startNanos = WallClock.monotonicNanos();
    private long lastNanos = startNanos;
    private int done;
    private int counterexamples;
    private FalsifyRun best;
    private boolean drawn;
    private boolean closed;

    FalsifyProgress(PrintWriter err, boolean terminal, int budget) {
        this.err = err;
        this.terminal = terminal;
        this.budget = budget;
    }

    @Override
    public synchronized void finished(FalsifyRun run) {
        done++;
        counterexamples += run.isCounterexample() ? 1 : 0;
        if (run.refused() == null && (best == null || run.objective() < best.objective()
                || run.objective() == best.objective() && run.run() < best.run())) {
            best = run;
        }
        long now = WallClock.monotonicNanos();
        if ((now - lastNanos) / 1e9 >= (terminal ? TERMINAL_INTERVAL_S : LOG_INTERVAL_S)) {
            lastNanos = now;
            draw();
        }
    }

    private void draw() {
        String line = String.format(Locale.ROOT, "falsify: %d/%d runs, %.0f s; best so far %s%s", done, budget,
                (WallClock.monotonicNanos() - startNanos) / 1e9,
                best == null ? "none" : FalsifyCommand.number(best.objective()) + " (run " + best.run() + ")",
                counterexamples == 0 ? "" : "; " + counterexamples + " below 0");
        if (terminal) {
            err.print("\r" + line + "   ");
            drawn = true;
        } else {
            err.println(line);
        }
        err.flush();
    }

    @Override
    public synchronized void close() {
        if (closed) {
            return;
        }
        closed = true;
        if (done > 0) {
            draw();
        }
        if (terminal && drawn) {
            err.println();
        }
        err.flush();
    }
}
