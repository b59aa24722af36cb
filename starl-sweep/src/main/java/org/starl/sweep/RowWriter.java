package org.starl.sweep;

import java.sql.SQLException;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.function.BooleanSupplier;

/**
 * Writes the rows of a sweep's runs from a thread of its own, as they come from the threads that
 * run them: no run waits for a commit, and the rows that arrive while one commit is under way
 * are committed together by the next (a group commit), so the table keeps up with runs of a
 * few milliseconds. A row is committed within one commit of its run's end, so a sweep stopped
 * at any point keeps all its runs but those few.
 */
final class RowWriter implements AutoCloseable {
    /** Put after the last row. */
    private static final RunRow END = null;

    private final ResultsTable table;
    private final LocalSweep.Listener listener;
    private final BooleanSupplier cancelled;
    private final BlockingQueue<List<RunRow>> queue = new LinkedBlockingQueue<>();
    private final Thread thread;
    private volatile Exception failure;
    private volatile int written;

    /** Starts the writer of {@code table}; {@code listener} hears of each row once it is committed. */
    RowWriter(ResultsTable table, LocalSweep.Listener listener, BooleanSupplier cancelled) {
        this.table = table;
        this.listener = listener;
        this.cancelled = cancelled;
        this.thread = new Thread(this::write, "starl-sweep-table");
        this.thread.setDaemon(true);
        this.thread.start();
    }

    /** Queues a finished run's row; from any thread. */
    void add(RunRow row) {
        queue.add(List.of(row));
    }

    /** True once a commit failed: the rows still to come would be lost, so no more runs should start. */
    boolean failed() {
        return failure != null;
    }

    /** The rows committed so far. */
    int written() {
        return written;
    }

    /** Waits until every queued row is committed (or dropped, once cancelled); throws the writer's failure. */
    @Override
    public void close() throws SQLException, InterruptedException {
        queue.add(java.util.Collections.singletonList(END));
        thread.join();
        if (failure instanceof SQLException sql) {
            throw sql;
        }
        if (failure instanceof RuntimeException runtime) {
            throw runtime;
        }
    }

    private void write() {
        List<List<RunRow>> taken = new ArrayList<>();
        try {
            while (true) {
                taken.clear();
                taken.add(queue.take());
                queue.drainTo(taken);
                List<RunRow> batch = new ArrayList<>();
                boolean end = false;
                for (List<RunRow> rows : taken) {
                    if (rows.get(0) == END) {
                        end = true;
                    } else {
                        batch.addAll(rows);
                    }
                }
                if (!batch.isEmpty() && !cancelled.getAsBoolean()) {
                    table.addAll(batch);
                    written += batch.size();
                    for (RunRow row : batch) {
                        listener.finished(row, LocalSweep.failed(row));
                    }
                }
                if (end) {
                    return;
                }
            }
        } catch (SQLException | RuntimeException e) {
            failure = e;
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
