package org.starl.runtime.position;

import org.starl.runtime.platform.PlatformParameters;

/**
 * How far a tracked body can have moved between two fixes: a fix further from the body's last
 * accepted fix than {@code maxSpeedMmPerS} times the time between them, plus
 * {@code jitterMm} for the tracker's noise, is implausible (a spoofed or garbled fix, a
 * marker swap) and is dropped. After more than {@code freshAfterMicros} without an accepted
 * fix any fix is believed afresh: the body may have been carried, and the old fix says
 * nothing any more.
 *
 * @param maxSpeedMmPerS   the fastest a body can move, mm/s, with a margin
 * @param jitterMm         how far two fixes of a body at rest may lie apart, mm
 * @param freshAfterMicros after how long without an accepted fix the next is believed whatever it says
 */
public record FixPlausibility(double maxSpeedMmPerS, double jitterMm, long freshAfterMicros) {
    /** A robot's limit is this many times its platform's top speed (a tracker overshoots, wheels slip). */
    public static final double SPEED_MARGIN = 2.0;
    /** Default noise allowance, mm: a camera tracker's jitter; motion capture does far better. */
    public static final double DEFAULT_JITTER_MM = 50;
    /** Default limit for bodies that are not robots of the team (a person running), mm/s. */
    public static final double OTHER_BODY_SPEED_MM_PER_S = 3000;

    /** Checks the ranges. */
    public FixPlausibility {
        if (!(maxSpeedMmPerS > 0) || Double.isInfinite(maxSpeedMmPerS)) {
            throw new IllegalArgumentException("maxSpeedMmPerS must be a positive number, was " + maxSpeedMmPerS);
        }
        if (!(jitterMm >= 0) || Double.isInfinite(jitterMm)) {
            throw new IllegalArgumentException("jitterMm must be a number >= 0, was " + jitterMm);
        }
        if (freshAfterMicros <= 0) {
            throw new IllegalArgumentException("freshAfterMicros must be positive, was " + freshAfterMicros);
        }
    }

    /**
     * A robot of {@code platform}: {@link #SPEED_MARGIN} times its top speed,
     * {@link #DEFAULT_JITTER_MM}, fresh after the staleness timeout.
     */
    public static FixPlausibility forPlatform(PlatformParameters platform, long staleMicros) {
        return new FixPlausibility(SPEED_MARGIN * platform.maxSpeedMmPerS(), DEFAULT_JITTER_MM, staleMicros);
    }

    /** The limit for bodies that are not robots: {@link #OTHER_BODY_SPEED_MM_PER_S}, or this one's if faster. */
    public FixPlausibility forOtherBodies() {
        return withMaxSpeed(Math.max(OTHER_BODY_SPEED_MM_PER_S, maxSpeedMmPerS));
    }

    /** The same with another speed limit. */
    public FixPlausibility withMaxSpeed(double newMaxSpeedMmPerS) {
        return new FixPlausibility(newMaxSpeedMmPerS, jitterMm, freshAfterMicros);
    }

    /** The same with another noise allowance. */
    public FixPlausibility withJitter(double newJitterMm) {
        return new FixPlausibility(maxSpeedMmPerS, newJitterMm, freshAfterMicros);
    }

    /**
     * True if a body can have moved {@code distanceMm} in {@code elapsedMicros} since its last
     * accepted fix (always, past {@link #freshAfterMicros}). A negative time counts as none.
     */
    public boolean allows(double distanceMm, long elapsedMicros) {
        if (elapsedMicros > freshAfterMicros) {
            return true;
        }
        double elapsedS = Math.max(0, elapsedMicros) / 1e6;
        return distanceMm <= maxSpeedMmPerS * elapsedS + jitterMm;
    }
}
