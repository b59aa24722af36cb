package org.starl.platforms.irobotcreate.driver;

import org.starl.runtime.geom.Angles;
import org.starl.runtime.geom.Pose;

/**
 * Dead reckoning from the Create's distance and angle packets (19 and 20): each pair is one
 * arc, the distance along it and the turn over it, so the chord is taken along the heading
 * halfway through the turn. Not thread-safe.
 */
public final class Odometry {
    private double x;
    private double y;
    private double z;
    private double theta;
    private double totalDistanceMm;
    private double totalAngleRad;

    /** Odometry starting at {@code start}. */
    public Odometry(Pose start) {
        reset(start);
    }

    /** Starts again from {@code start}; the totals are kept. */
    public void reset(Pose start) {
        x = start.position().x();
        y = start.position().y();
        z = start.position().z();
        theta = Angles.wrapRad(start.yawRad());
    }

    /** Adds an arc of {@code distanceMm} (forward positive) turning {@code angleRad} (counter-clockwise positive). */
    public void update(double distanceMm, double angleRad) {
        double chord = Math.abs(angleRad) < 1e-9 ? distanceMm : 2 * distanceMm / angleRad * Math.sin(angleRad / 2);
        double along = theta + angleRad / 2;
        x += chord * Math.cos(along);
        y += chord * Math.sin(along);
        theta = Angles.wrapRad(theta + angleRad);
        totalDistanceMm += distanceMm;
        totalAngleRad += angleRad;
    }

    /** The pose reckoned so far. */
    public Pose pose() {
        return Pose.of(x, y, z, theta);
    }

    /** The sum of all distances added, mm. */
    public double totalDistanceMm() {
        return totalDistanceMm;
    }

    /** The sum of all angles added, rad (not wrapped). */
    public double totalAngleRad() {
        return totalAngleRad;
    }
}
