package org.starl.runtime.time;

import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.ScheduledFuture;
import java.util.concurrent.TimeUnit;
import java.util.function.Consumer;

/**
 * The real clock of a robot: wall time and one task thread.
 *
 * <p>This is the only class of the project allowed to read {@code System.nanoTime} and to let
 * a thread sleep (through the scheduled executor); everything else asks a {@link Clock}, so
 * that the simulator can substitute virtual time.
 */
public final class WallClock implements Clock, AutoCloseable {
    private final ScheduledExecutorService executor;
    private final long epochOffsetMicros;
    private final long startNanos;
    private final Consumer<Throwable> uncaught;

    /**
     * Creates a clock with its own task thread.
     *
     * @param threadName name of the task thread, e.g. {@code "starl-robot-3"}
     * @param uncaught   receives any exception a task throws; the task thread keeps running
     */
    public WallClock(String threadName, Consumer<Throwable> uncaught) {
        this.uncaught = uncaught;
        this.executor = Executors.newSingleThreadScheduledExecutor(runnable -> {
            Thread thread = new Thread(runnable, threadName);
            thread.setDaemon(true);
            return thread;
        });
        this.startNanos = System.nanoTime();
        this.epochOffsetMicros = System.currentTimeMillis() * 1000L;
    }

    /**
     * Nanoseconds from an arbitrary origin, for measuring elapsed wall time (benchmarks, the
     * staleness of a position fix). Never for anything a simulation runs: ask a {@link Clock}.
     */
    public static long monotonicNanos() {
        return System.nanoTime();
    }

    @Override
    public long nowMicros() {
        // Monotonic: wall time at start plus elapsed monotonic time, so a clock step of the OS
        // never makes time go backwards inside one run.
        return epochOffsetMicros + (System.nanoTime() - startNanos) / 1000L;
    }

    @Override
    public TaskHandle schedule(long delayMicros, Runnable task) {
        return new FutureHandle(executor.schedule(guarded(task), Math.max(0, delayMicros), TimeUnit.MICROSECONDS));
    }

    @Override
    public TaskHandle schedulePeriodic(long initialDelayMicros, long periodMicros, Runnable task) {
        if (periodMicros <= 0) {
            throw new IllegalArgumentException("periodMicros must be positive, was " + periodMicros);
        }
        return new FutureHandle(executor.scheduleAtFixedRate(
                guarded(task), Math.max(0, initialDelayMicros), periodMicros, TimeUnit.MICROSECONDS));
    }

    /** Stops the task thread; tasks not yet started never run. */
    @Override
    public void close() {
        executor.shutdownNow();
    }

    /** Waits up to {@code timeoutMs} for the task thread to end after {@link #close()}. */
    public boolean awaitTermination(long timeoutMs) throws InterruptedException {
        return executor.awaitTermination(timeoutMs, TimeUnit.MILLISECONDS);
    }

    private Runnable guarded(Runnable task) {
        // A periodic task that throws would be silently descheduled by the executor; report instead.
        return () -> {
            try {
                task.run();
            } catch (RuntimeException | Error e) {
                uncaught.accept(e);
            }
        };
    }

    private static final class FutureHandle implements TaskHandle {
        private final ScheduledFuture<?> future;

        FutureHandle(ScheduledFuture<?> future) {
            this.future = future;
        }

        @Override
        public void cancel() {
            future.cancel(false);
        }

        @Override
        public boolean isCancelled() {
            return future.isCancelled();
        }
    }
}
