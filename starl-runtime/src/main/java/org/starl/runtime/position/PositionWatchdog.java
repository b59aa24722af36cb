package org.starl.runtime.position;

import org.starl.runtime.time.Clock;

/**
 * Watches the age of the last position fix on the robot's clock. A robot that has had no
 * fix for longer than the timeout does not know where it is: the watchdog calls
 * {@link Listener#stale()} once, and {@link Listener#fresh()} when fixes come back. It starts
 * stale: nothing may move before the first fix.
 */
public final class PositionWatchdog {
    /** Told when the fixes stop and when they come back; called on the clock. */
    public interface Listener {
        /** No fix for longer than the timeout. */
        void stale();

        /** A fix arrived after {@link #stale()}. */
        void fresh();
    }

    private final Clock clock;
    private final long timeoutMicros;
    private final Listener listener;
    private long lastFixMicros;
    private boolean stale = true;
    private boolean seenFix;
    private Clock.TaskHandle check;

    /** A watchdog allowing {@code timeoutMicros} between fixes; nothing happens until {@link #start()}. */
    public PositionWatchdog(Clock clock, long timeoutMicros, Listener listener) {
        if (timeoutMicros <= 0) {
            throw new IllegalArgumentException("timeoutMicros must be positive, was " + timeoutMicros);
        }
        this.clock = clock;
        this.timeoutMicros = timeoutMicros;
        this.listener = listener;
    }

    /** Starts checking, four times per timeout. Call on the clock. */
    public void start() {
        check = clock.schedulePeriodic(timeoutMicros / 4, Math.max(1, timeoutMicros / 4), this::check);
    }

    /** Stops checking. */
    public void stop() {
        if (check != null) {
            check.cancel();
        }
    }

    /** A fix arrived now. Call on the clock. */
    public void fixed() {
        lastFixMicros = clock.nowMicros();
        seenFix = true;
        if (stale) {
            stale = false;
            listener.fresh();
        }
    }

    /** True while there is no recent fix. */
    public boolean isStale() {
        return stale;
    }

    private void check() {
        if (!stale && seenFix && clock.nowMicros() - lastFixMicros > timeoutMicros) {
            stale = true;
            listener.stale();
        }
    }
}
