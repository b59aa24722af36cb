package org.starl.cli;

import java.io.PrintWriter;
import java.time.Duration;
import java.util.concurrent.atomic.AtomicInteger;
import me.tongfei.progressbar.DelegatingProgressBarConsumer;
import me.tongfei.progressbar.ProgressBar;
import me.tongfei.progressbar.ProgressBarBuilder;
import me.tongfei.progressbar.ProgressBarStyle;
import org.starl.sweep.LocalSweep;
import org.starl.sweep.RunRow;

/**
 * The progress of {@code starl sweep} on stderr: a bar of runs done, with the failures so far and
 * an estimate of the time left. On a terminal the bar redraws in place; otherwise (a log, CI) it
 * prints a line every {@link #LOG_INTERVAL}.
 */
final class SweepProgress implements LocalSweep.Listener, AutoCloseable {
    /** How often the bar is written as a line of its own when stderr is no terminal. */
    static final Duration LOG_INTERVAL = Duration.ofSeconds(10);

    private final PrintWriter err;
    private final boolean terminal;
    private final AtomicInteger failed = new AtomicInteger();
    private ProgressBar bar;

    SweepProgress(PrintWriter err, boolean terminal) {
        this.err = err;
        this.terminal = terminal;
    }

    @Override
    public synchronized void started(int runs, int skipped) {
        ProgressBarBuilder builder = new ProgressBarBuilder().setTaskName("sweep").setInitialMax(runs).setStyle(ProgressBarStyle.ASCII);
        if (terminal) {
            builder.setConsumer(new DelegatingProgressBarConsumer(line -> {
                err.print('\r' + line);
                err.flush();
            }, 100)).setUpdateIntervalMillis(500);
        } else {
            builder.setConsumer(new DelegatingProgressBarConsumer(line -> {
                err.println(line);
                err.flush();
            }, 100))
                    .setUpdateIntervalMillis((int) LOG_INTERVAL.toMillis());
        }
        bar = builder.startsFrom(skipped, Duration.ZERO).build();
        bar.setExtraMessage(skipped > 0 ? skipped + " done before" : "");
    }

    @Override
    public synchronized void finished(RunRow row, boolean runFailed) {
        int failures = runFailed ? failed.incrementAndGet() : failed.get();
        bar.setExtraMessage(failures == 0 ? "" : failures + " failed");
        bar.step();
    }

    @Override
    public synchronized void close() {
        if (bar != null) {
            bar.close();
            bar = null;
            if (terminal) {
                err.println();
            }
            err.flush();
        }
    }
}
