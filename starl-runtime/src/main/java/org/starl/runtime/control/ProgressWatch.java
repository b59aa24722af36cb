package org.starl.runtime.control;

/**
 * Whether a robot is getting anywhere on its call: the remaining length of its route, watched
 * over time. Progress is the remaining length falling by {@code stepMm} below the best it has
 * been. A robot without progress for {@link #JAM_AFTER_MICROS} is <em>jammed</em> (collision
 * avoidance then breaks the tie by robot id); one without progress for its platform's stuck
 * time is <em>stuck</em>, and the controller gives the call up as blocked. A robot that is
 * making way for another (yielding) or is within {@code q_d} of its target is not getting
 * stuck, whatever its distance does.
 */
final class ProgressWatch {
    /** Without progress this long a robot is jammed: 1.5 s. */
    static final long JAM_AFTER_MICROS = 1_500_000;

    private final double stepMm;
    private final long stuckAfterMicros;
    private double bestRemainingMm = Double.POSITIVE_INFINITY;
    private long lastProgressMicros;
    private long stuckClockMicros;

    /**
     * @param stepMm           how much nearer counts as progress, mm
     * @param stuckAfterMicros how long without progress makes a robot stuck
     */
    ProgressWatch(double stepMm, long stuckAfterMicros) {
        this.stepMm = stepMm;
        this.stuckAfterMicros = stuckAfterMicros;
    }

    /** A new call (or fixes back after a gap): the clocks start again. */
    void restart(long nowMicros) {
        bestRemainingMm = Double.POSITIVE_INFINITY;
        lastProgressMicros = nowMicros;
        stuckClockMicros = nowMicros;
    }

    /** A new route for the same call: its length is the new best, the clocks run on. */
    void newRoute() {
        bestRemainingMm = Double.POSITIVE_INFINITY;
    }

    /**
     * One observation.
     *
     * @param remainingMm how far the robot still has to go along its route
     * @param yielding    the robot is making way for another
     * @param atTarget    the robot is within q_d of its target
     */
    void observe(long nowMicros, double remainingMm, boolean yielding, boolean atTarget) {
        if (remainingMm < bestRemainingMm - stepMm || bestRemainingMm == Double.POSITIVE_INFINITY) {
            bestRemainingMm = remainingMm;
            lastProgressMicros = nowMicros;
            stuckClockMicros = nowMicros;
        } else if (atTarget) {
            lastProgressMicros = nowMicros;
            stuckClockMicros = nowMicros;
        } else if (yielding) {
            // Pushed back on purpose: progress counts again from here, and the robot is not stuck.
            bestRemainingMm = remainingMm;
            stuckClockMicros = nowMicros;
        }
    }

    /** True once there has been no progress for {@link #JAM_AFTER_MICROS}. */
    boolean jammed(long nowMicros) {
        return nowMicros - lastProgressMicros >= JAM_AFTER_MICROS;
    }

    /** True once there has been no progress, nor any yielding, for the stuck time. */
    boolean stuck(long nowMicros) {
        return nowMicros - stuckClockMicros >= stuckAfterMicros;
    }
}
