package org.starl.runtime.position;

import java.util.Arrays;
import org.starl.runtime.time.Clock;

/**
 * Watches the robot's own position fixes on its clock. A robot that has had no fix for longer
 * than the timeout does not know where it is: the watchdog calls {@link Listener#stale()}
 * once, and {@link Listener#fresh()} when fixes come back. A feed that keeps sending
 * implausible fixes ({@value #DISTRUST_AFTER} within one timeout) cannot be trusted either,
 * even if plausible ones come between them (a spoofer interleaving its fixes with the true
 * ones): the watchdog calls {@link Listener#distrusted()} and the robot holds as on a stale
 * feed, until a plausible fix arrives with fewer than {@value #DISTRUST_AFTER} implausible
 * ones in the last timeout. It starts stale: nothing may move before the first fix.
 */
public final class PositionWatchdog {
    /** Implausible fixes within one timeout that make the feed untrusted. */
    public static final int DISTRUST_AFTER = 3;

    /** Told when the fixes stop and when they come back; called on the clock. */
    public interface Listener {
        /** No fix for longer than the timeout. */
        void stale();

        /** {@value PositionWatchdog#DISTRUST_AFTER} implausible fixes within the timeout; by default the same as {@link #stale()}. */
        default void distrusted() {
            stale();
        }

        /** A fix arrived after {@link #stale()} or {@link #distrusted()}, and the feed is trusted again. */
        void fresh();
    }

    private final Clock clock;
    private final long timeoutMicros;
    private final Listener listener;
    /** When the last {@value #DISTRUST_AFTER} implausible fixes came, a ring; {@link Long#MIN_VALUE} for none. */
    private final long[] implausibleMicros = new long[DISTRUST_AFTER];
    private int nextImplausible;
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
        Arrays.fill(implausibleMicros, Long.MIN_VALUE);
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

    /** A plausible fix arrived now. Call on the clock. */
    public void fixed() {
        lastFixMicros = clock.nowMicros();
        seenFix = true;
        if (stale && !distrusting(lastFixMicros)) {
            stale = false;
            listener.fresh();
        }
    }

    /** A fix arrived now and was dropped as implausible. Call on the clock. */
    public void implausible() {
        long now = clock.nowMicros();
        implausibleMicros[nextImplausible] = now;
        nextImplausible = (nextImplausible + 1) % DISTRUST_AFTER;
        if (!stale && distrusting(now)) {
            stale = true;
            listener.distrusted();
        }
    }

    /** True while there is no recent fix, or the feed is not trusted. */
    public boolean isStale() {
        return stale;
    }

    /** True if the last {@value #DISTRUST_AFTER} implausible fixes all came within the timeout before {@code now}. */
    private boolean distrusting(long nowMicros) {
        long oldest = implausibleMicros[nextImplausible];
        return oldest != Long.MIN_VALUE && nowMicros - oldest <= timeoutMicros;
    }

    private void check() {
        if (!stale && seenFix && clock.nowMicros() - lastFixMicros > timeoutMicros) {
            stale = true;
            listener.stale();
        }
    }
}
