package org.starl.runtime.position;

import org.starl.runtime.geom.ItemPosition;

/**
 * The accepted fixes of one tracked body, judged by a {@link FixPlausibility}: the first fix
 * is believed, and so is the first after a long gap; every other fix must lie within reach
 * of the last accepted one, or it is dropped and counted. A dropped fix does not move the
 * reference, so one wild fix costs only itself: the next true fix is judged against the last
 * true one. Used on the robot's clock.
 */
public final class PlausibleTrack {
    /** What became of an offered fix. */
    public enum Verdict {
        /** Within reach of the last accepted fix. */
        ACCEPTED,
        /** Believed without comparison: the first fix, or the first after a long gap. */
        FRESH,
        /** Beyond reach: dropped. */
        IMPLAUSIBLE;

        /** True unless the fix was dropped. */
        public boolean accepted() {
            return this != IMPLAUSIBLE;
        }
    }

    private final FixPlausibility plausibility;
    private ItemPosition last;
    private long lastMicros;
    private long implausible;

    /** A track with no fix yet. */
    public PlausibleTrack(FixPlausibility plausibility) {
        this.plausibility = plausibility;
    }

    /** Judges a fix at {@code position} that arrived at {@code nowMicros}; an accepted one becomes the reference. */
    public Verdict offer(ItemPosition position, long nowMicros) {
        Verdict verdict;
        if (last == null || nowMicros - lastMicros > plausibility.freshAfterMicros()) {
            verdict = Verdict.FRESH;
        } else if (plausibility.allows(distanceMm(last, position), nowMicros - lastMicros)) {
            verdict = Verdict.ACCEPTED;
        } else {
            implausible++;
            return Verdict.IMPLAUSIBLE;
        }
        last = position;
        lastMicros = nowMicros;
        return verdict;
    }

    /** True once a fix was accepted. */
    public boolean hasFix() {
        return last != null;
    }

    /** When the last fix was accepted (meaningless before {@link #hasFix()}). */
    public long lastMicros() {
        return lastMicros;
    }

    /** Fixes dropped as implausible so far. */
    public long implausible() {
        return implausible;
    }

    /** The rules this track judges by. */
    public FixPlausibility plausibility() {
        return plausibility;
    }

    private static double distanceMm(ItemPosition a, ItemPosition b) {
        double dx = b.x() - a.x();
        double dy = b.y() - a.y();
        double dz = b.z() - a.z();
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }
}
