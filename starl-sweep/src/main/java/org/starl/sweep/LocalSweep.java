package org.starl.sweep;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.sql.SQLException;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.ThreadFactory;
import java.util.concurrent.atomic.AtomicInteger;

/**
 * Runs a sweep on this machine: its unfinished runs on {@code jobs} threads at once, each row
 * into the {@link ResultsTable} the moment its run ends, the traces kept as asked. Rows are the
 * same whatever the number of jobs (only {@code wall_s} differs); the order in which runs end
 * does not matter, since each row carries its run's number.
 */
public final class LocalSweep {
    /** Told of the sweep's progress, from the threads that run it. */
    public interface Listener {
        /** A listener told nothing. */
        Listener SILENT = new Listener() {
            @Override
            public void started(int runs, int skipped) {
            }

            @Override
            public void finished(RunRow row, boolean failed) {
            }
        };

        /** Before the first run: how many runs the sweep has, and how many a resume skips. */
        void started(int runs, int skipped);

        /** A run ended; {@code failed} if it missed its goal, violated a property or a program stopped. */
        void finished(RunRow row, boolean failed);
    }

    /**
     * What the sweep did.
     *
     * @param failed the runs in the table, of this time and before, that failed
     */
    public record Summary(int runs, int skipped, int ran, int failed, boolean cancelled) {
    }

    /** The traces' directory in a sweep's directory. */
    public static final String TRACES = "traces";

    private final Sweep sweep;
    private final RunExecutor executor;
    private final Path dir;
    private final int jobs;
    private final KeepTraces keep;
    private volatile boolean cancelled;

    /**
     * A sweep of {@code sweep} into {@code dir} on {@code jobs} threads, keeping the traces
     * {@code keep} says; its programs are compiled when it {@linkplain #run runs}.
     */
    public LocalSweep(Sweep sweep, Path dir, int jobs, KeepTraces keep) {
        this(sweep, null, dir, jobs, keep);
    }

    /** As {@link #LocalSweep(Sweep, Path, int, KeepTraces)}, with the programs compiled already in {@code executor}. */
    public LocalSweep(Sweep sweep, RunExecutor executor, Path dir, int jobs, KeepTraces keep) {
        if (jobs < 1) {
            throw new IllegalArgumentException("jobs must be at least 1, not " + jobs);
        }
        this.sweep = sweep;
        this.executor = executor;
        this.dir = dir;
        this.jobs = jobs;
        this.keep = keep;
    }

    /**
     * Runs every run not finished already in {@code dir}, then writes the Parquet copy.
     *
     * @throws SweepException if a program does not compile, a goal names a missing variable, or the
     *                        directory holds another sweep's results
     */
    public Summary run(Listener listener) throws SweepException, InterruptedException {
        RunExecutor executor = this.executor != null ? this.executor : new RunExecutor(sweep);
        try (ResultsTable table = ResultsTable.open(dir, sweep)) {
            Map<Integer, String> finished = table.finished();
            List<RunSpec> todo = new ArrayList<>();
            for (RunSpec spec : sweep.runs()) {
                if (!spec.key().equals(finished.get(spec.run()))) {
                    todo.add(spec);
                }
            }
            int skipped = sweep.runs().size() - todo.size();
            listener.started(sweep.runs().size(), skipped);
            ExecutorService pool = Executors.newFixedThreadPool(Math.min(jobs, Math.max(1, todo.size())),
                    threads("starl-sweep-"));
            RowWriter writer = new RowWriter(table, listener, () -> cancelled);
            int written;
            try {
                List<Future<?>> futures = new ArrayList<>();
                for (RunSpec spec : todo) {
                    futures.add(pool.submit(() -> {
                        if (!cancelled && !writer.failed()) {
                            writer.add(runOne(executor, spec));
                        }
                        return null;
                    }));
                }
                for (Future<?> future : futures) {
                    await(future);
                }
            } finally {
                pool.shutdownNow();
                writer.close();
                written = writer.written();
            }
            if (!cancelled) {
                table.exportParquet();
            }
            return new Summary(sweep.runs().size(), skipped, written, table.failedRuns(), cancelled);
        } catch (SQLException e) {
            throw new SweepException(dir.resolve(ResultsTable.DATABASE), 0, 0, "", "cannot write the results: "
                    + e.getMessage());
        }
    }

    /**
     * Stops the sweep: no run starts after this and no row is added; the runs under way finish
     * unrecorded (a resume runs them again), then {@link #run} returns. For Ctrl-C and for tests
     * of resuming.
     */
    public void cancel() {
        // Only the flag: a queued run then returns at once, so every future completes and run() returns.
        cancelled = true;
    }

    /** Waits for {@code task}; its failure stops the sweep and is thrown here. */
    private void await(Future<?> task) throws InterruptedException, SQLException {
        try {
            task.get();
        } catch (ExecutionException e) {
            cancel();
            Throwable cause = e.getCause();
            if (cause instanceof SQLException sql) {
                throw sql;
            }
            if (cause instanceof RuntimeException runtime) {
                throw runtime;
            }
            throw new IllegalStateException(cause);
        }
    }

    /** Failed: missed its goal, violated a property, or a program stopped on a run-time error. */
    static boolean failed(RunRow row) {
        return !(Boolean) row.get("goal_met") || (Integer) row.get("violations") > 0 || (Integer) row.get("stopped") > 0;
    }

    private RunRow runOne(RunExecutor executor, RunSpec spec) {
        Path kept = dir.resolve(TRACES).resolve(String.format(Locale.ROOT, "run-%06d.jsonl", spec.run()));
        if (keep == KeepTraces.none) {
            return executor.run(spec, null);
        }
        Path partial = kept.resolveSibling(kept.getFileName() + ".part");
        RunRow row = executor.run(spec, partial);
        try {
            if (keep == KeepTraces.all || failed(row)) {
                Files.move(partial, kept, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
                return row.with("trace", dir.relativize(kept).toString().replace('\\', '/'));
            }
            Files.deleteIfExists(partial);
            return row;
        } catch (IOException e) {
            throw new UncheckedIOException("run " + spec.run() + ": cannot keep its trace " + kept + ": "
                    + e.getMessage(), e);
        }
    }

    private static ThreadFactory threads(String prefix) {
        AtomicInteger count = new AtomicInteger();
        return task -> {
            Thread thread = new Thread(task, prefix + count.incrementAndGet());
            thread.setDaemon(true);
            return thread;
        };
    }
}
