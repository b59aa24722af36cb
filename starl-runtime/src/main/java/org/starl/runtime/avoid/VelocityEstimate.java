package org.starl.runtime.avoid;

/**
 * A velocity in the plane estimated from successive positions, low-pass filtered (first order,
 * with a time constant), as a robot on a position feed estimates its own and the others':
 * motion capture gives positions, not velocities. Positions at the same instant as the last
 * are ignored.
 */
public final class VelocityEstimate {
    private final double filterS;
    private boolean hasLast;
    private double lastX;
    private double lastY;
    private long lastMicros;
    private double vx;
    private double vy;

    /** An estimate filtered with time constant {@code filterS}, s. */
    public VelocityEstimate(double filterS) {
        this.filterS = filterS;
    }

    /** Forgets every position: the velocity is zero until two positions have come. */
    public void reset() {
        hasLast = false;
        vx = 0;
        vy = 0;
    }

    /** A position, mm, at {@code nowMicros}. */
    public void update(double xMm, double yMm, long nowMicros) {
        if (hasLast && nowMicros > lastMicros) {
            double dtS = (nowMicros - lastMicros) / 1e6;
            double alpha = 1 - Math.exp(-dtS / filterS);
            vx += alpha * ((xMm - lastX) / dtS - vx);
            vy += alpha * ((yMm - lastY) / dtS - vy);
        }
        hasLast = true;
        lastX = xMm;
        lastY = yMm;
        lastMicros = nowMicros;
    }

    /** The velocity, mm/s. */
    public double xMmPerS() {
        return vx;
    }

    /** The velocity, mm/s. */
    public double yMmPerS() {
        return vy;
    }
}
