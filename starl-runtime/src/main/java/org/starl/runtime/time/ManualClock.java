package org.starl.runtime.time;

import java.util.PriorityQueue;

/**
 * A deterministic clock that moves only when told to: tasks run in (due time, scheduling
 * order), on the caller's thread. Used by tests and tools that need reproducible time.
 */
public final class ManualClock implements Clock {
    private final PriorityQueue<Entry> queue = new PriorityQueue<>();
    private long nowMicros;
    private long nextSequence;

    /** A clock at time 0. */
    public ManualClock() {
        this(0);
    }

    /** A clock at {@code startMicros}. */
    public ManualClock(long startMicros) {
        this.nowMicros = startMicros;
    }

    @Override
    public long nowMicros() {
        return nowMicros;
    }

    @Override
    public TaskHandle schedule(long delayMicros, Runnable task) {
        Entry entry = new Entry(nowMicros + Math.max(0, delayMicros), nextSequence++, 0, task);
        queue.add(entry);
        return entry;
    }

    @Override
    public TaskHandle schedulePeriodic(long initialDelayMicros, long periodMicros, Runnable task) {
        if (periodMicros <= 0) {
            throw new IllegalArgumentException("periodMicros must be positive, was " + periodMicros);
        }
        Entry entry = new Entry(nowMicros + Math.max(0, initialDelayMicros), nextSequence++, periodMicros, task);
        queue.add(entry);
        return entry;
    }

    /** Runs every task due at or before {@code timeMicros}, then sets the time to it. */
    public void advanceTo(long timeMicros) {
        while (!queue.isEmpty() && queue.peek().dueMicros <= timeMicros) {
            runNext();
        }
        nowMicros = Math.max(nowMicros, timeMicros);
    }

    /** Runs every task due within the next {@code deltaMicros}. */
    public void advanceBy(long deltaMicros) {
        advanceTo(nowMicros + deltaMicros);
    }

    /** Runs the earliest pending task, moving time to its due time. Returns false if none is pending. */
    public boolean runNext() {
        Entry entry = queue.poll();
        while (entry != null && entry.isCancelled()) {
            entry = queue.poll();
        }
        if (entry == null) {
            return false;
        }
        nowMicros = Math.max(nowMicros, entry.dueMicros);
        if (entry.periodMicros > 0) {
            // The same entry comes round again: its next time and a new place in the order, as a new
            // entry would have, without one for every period of every periodic task.
            entry.dueMicros += entry.periodMicros;
            entry.sequence = nextSequence++;
            queue.add(entry);
        }
        entry.task.run();
        return true;
    }

    /**
     * When the earliest task still to run is due, or {@link Long#MAX_VALUE} if none is pending
     * (cancelled tasks at the head of the queue are dropped on the way).
     */
    public long nextDueMicros() {
        while (!queue.isEmpty() && queue.peek().isCancelled()) {
            queue.poll();
        }
        return queue.isEmpty() ? Long.MAX_VALUE : queue.peek().dueMicros;
    }

    /** Number of tasks waiting (cancelled ones included until they are reached). */
    public int pendingTasks() {
        return queue.size();
    }

    /** A task in the queue; a periodic one is the same entry each period, with its next time and order. */
    private static final class Entry implements Comparable<Entry>, TaskHandle {
        long dueMicros;
        long sequence;
        final long periodMicros;
        final Runnable task;
        private boolean cancelled;

        Entry(long dueMicros, long sequence, long periodMicros, Runnable task) {
            this.dueMicros = dueMicros;
            this.sequence = sequence;
            this.periodMicros = periodMicros;
            this.task = task;
        }

        @Override
        public int compareTo(Entry other) {
            int byTime = Long.compare(dueMicros, other.dueMicros);
            return byTime != 0 ? byTime : Long.compare(sequence, other.sequence);
        }

        @Override
        public void cancel() {
            cancelled = true;
        }

        @Override
        public boolean isCancelled() {
            return cancelled;
        }
    }
}
