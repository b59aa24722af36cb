package org.starl.platforms.ardrone2;

import org.starl.platforms.ardrone2.control.DroneControl;
import org.starl.platforms.ardrone2.control.DroneLimits;
import org.starl.platforms.ardrone2.control.FlightState;
import org.starl.runtime.geom.Angles;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.PlanarLengths;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.platform.WaypointTracker;

/**
 * The AR.Drone's way-point tracker (paper §3.1): drives a {@link DroneControl}, the model's or
 * the driver's, from position fixes alone.
 *
 * <ul>
 *   <li>Landed, it takes off; while taking off (or landing, or in an emergency) it commands
 *       nothing, since the firmware would ignore it.</li>
 *   <li>In the air: pitch and roll from the cascade of {@link TrackerGains}, resolved in the
 *       drone's frame; gaz the vertical part of the desired velocity (one 3D vector, so legs
 *       stay straight); a yaw rate that turns the nose
 *       towards the way-point while it is farther than {@link TrackerGains#faceBeyondMm()}.
 *       All within the {@link DroneLimits}: the horizontal acceleration asked for is capped at
 *       what the tilt limit gives, so that capping keeps its direction.</li>
 *   <li>The velocity is estimated from successive fixes (a fix repeated unchanged is not new
 *       information), low-pass filtered.</li>
 *   <li>{@link #hold()} hovers; the wind the integral has learnt is kept for the next leg. A
 *       hovering drone drifts with the wind, so {@link #holdsStill()} is false and the
 *       controller keeps a drone at a target it has reached by stepping on towards it.</li>
 * </ul>
 */
public final class DroneTracker implements WaypointTracker {
    /** The integral learns only while the velocity error is below this, mm/s (conditional integration). */
    static final double INTEGRATE_BELOW_MM_PER_S = 250;

    private final TrackerGains gains;
    private final DroneControl control;
    private final double maxAccelMmPerS2;

    private boolean hasFix;
    private double lastX;
    private double lastY;
    private double lastZ;
    private double sinceFixS;
    private boolean hasVelocity;
    private double vx;
    private double vy;
    private double integralX;
    private double integralY;

    /** A tracker commanding {@code control} with {@code gains}. */
    public DroneTracker(TrackerGains gains, DroneControl control) {
        this.gains = gains;
        this.control = control;
        this.maxAccelMmPerS2 = DroneModel.G_MM_PER_S2 * Math.tan(control.limits().maxTiltRad());
    }

    @Override
    public void step(Pose current, ItemPosition waypoint, double dtS) {
        if (!readyToFly(current, dtS)) {
            return;
        }
        ItemPosition p = current.position();
        double ex = waypoint.x() - p.x();
        double ey = waypoint.y() - p.y();
        double ez = waypoint.z() - p.z();

        // One desired velocity in 3D, capped as a whole so that its direction, and so the path, stays straight.
        double k = gains.positionGainPerS();
        double vdx = k * ex;
        double vdy = k * ey;
        double vdz = k * ez;
        double scale = 1;
        double horizontalSpeed = PlanarLengths.length(vdx, vdy);
        if (horizontalSpeed > gains.maxSpeedMmPerS()) {
            scale = gains.maxSpeedMmPerS() / horizontalSpeed;
        }
        if (Math.abs(vdz) * scale > control.limits().maxVerticalSpeedMmPerS()) {
            scale = control.limits().maxVerticalSpeedMmPerS() / Math.abs(vdz);
        }
        command(current, vdx * scale, vdy * scale, vdz * scale, ex, ey, dtS);
    }

    /**
     * Flies at the horizontal velocity asked for (collision avoidance's), through the same
     * cascade as {@link #step}; the vertical part heads for the way-point's height.
     */
    @Override
    public void followVelocity(Pose current, double vxMmPerS, double vyMmPerS, ItemPosition waypoint, double dtS) {
        if (!readyToFly(current, dtS)) {
            return;
        }
        ItemPosition p = current.position();
        double vdz = DroneLimits.clamp(gains.positionGainPerS() * (waypoint.z() - p.z()),
                control.limits().maxVerticalSpeedMmPerS());
        double speed = PlanarLengths.length(vxMmPerS, vyMmPerS);
        double scale = speed > gains.maxSpeedMmPerS() ? gains.maxSpeedMmPerS() / speed : 1;
        command(current, vxMmPerS * scale, vyMmPerS * scale, vdz, waypoint.x() - p.x(), waypoint.y() - p.y(), dtS);
    }

    /**
     * What every step does first: a landed drone takes off; the fix updates the velocity
     * estimate; true if the drone takes flight commands now (not while taking off or landing).
     */
    private boolean readyToFly(Pose current, double dtS) {
        FlightState state = control.flightState();
        if (state == FlightState.LANDED) {
            forgetFixes();
            control.takeOff();
            return false;
        }
        estimateVelocity(current.position(), dtS);
        return state.acceptsFlightCommands();
    }

    /** Tilts, climbs and turns for the desired velocity (vdx, vdy, vdz); the nose turns towards (ex, ey) ahead. */
    private void command(Pose current, double vdx, double vdy, double vdz, double ex, double ey, double dtS) {
        DroneLimits limits = control.limits();
        double evx = vdx - vx;
        double evy = vdy - vy;
        integrate(evx, evy, dtS);
        double ax = gains.velocityGainPerS() * evx + gains.dragFeedForwardPerS() * vdx + integralX;
        double ay = gains.velocityGainPerS() * evy + gains.dragFeedForwardPerS() * vdy + integralY;
        double accel = PlanarLengths.length(ax, ay);
        if (accel > maxAccelMmPerS2) {
            ax *= maxAccelMmPerS2 / accel;
            ay *= maxAccelMmPerS2 / accel;
        }
        double cosYaw = Math.cos(current.yawRad());
        double sinYaw = Math.sin(current.yawRad());
        double forward = ax * cosYaw + ay * sinYaw;
        double right = ax * sinYaw - ay * cosYaw;
        double pitch = DroneLimits.clamp(-Math.atan(forward / DroneModel.G_MM_PER_S2), limits.maxTiltRad());
        double roll = DroneLimits.clamp(Math.atan(right * Math.cos(pitch) / DroneModel.G_MM_PER_S2),
                limits.maxTiltRad());

        double gaz = DroneLimits.clamp(vdz, limits.maxVerticalSpeedMmPerS());
        double yawRate = 0;
        if (PlanarLengths.length(ex, ey) > gains.faceBeyondMm()) {
            double headingError = Angles.wrapRad(Math.atan2(ey, ex) - current.yawRad());
            yawRate = DroneLimits.clamp(gains.yawGainPerS() * headingError, limits.maxYawRateRadPerS());
        }
        control.setPitch(pitch);
        control.setRoll(roll);
        control.setGaz(gaz);
        control.setYawSpeed(yawRate);
    }

    @Override
    public void hold() {
        control.hover();
        // The tracker may not be stepped while holding: the next fix starts a new estimate.
        forgetFixes();
    }

    /** A hovering drone drifts in wind: the controller keeps it at a reached target by stepping this tracker. */
    @Override
    public boolean holdsStill() {
        return false;
    }

    /** The integral term now, mm/s² along world x and y: the wind force per unit mass it has learnt, negated. */
    public double[] integralMmPerS2() {
        return new double[] {integralX, integralY};
    }

    private void integrate(double evx, double evy, double dtS) {
        if (PlanarLengths.length(evx, evy) > INTEGRATE_BELOW_MM_PER_S) {
            // Accelerating or braking: the error is the tracker's own transient, not the wind's push.
            return;
        }
        integralX += gains.velocityIntegralGainPerS2() * evx * dtS;
        integralY += gains.velocityIntegralGainPerS2() * evy * dtS;
        double size = PlanarLengths.length(integralX, integralY);
        double limit = gains.integralLimitMmPerS2();
        if (size > limit) {
            integralX *= limit / size;
            integralY *= limit / size;
        }
    }

    private void estimateVelocity(ItemPosition p, double dtS) {
        if (!hasFix) {
            hasFix = true;
            remember(p);
            return;
        }
        sinceFixS += dtS;
        if (p.x() == lastX && p.y() == lastY && p.z() == lastZ) {
            return;
        }
        double rawX = (p.x() - lastX) / sinceFixS;
        double rawY = (p.y() - lastY) / sinceFixS;
        if (!hasVelocity || gains.velocityFilterS() == 0) {
            vx = rawX;
            vy = rawY;
            hasVelocity = true;
        } else {
            double alpha = 1 - Math.exp(-sinceFixS / gains.velocityFilterS());
            vx += alpha * (rawX - vx);
            vy += alpha * (rawY - vy);
        }
        remember(p);
    }

    private void remember(ItemPosition p) {
        lastX = p.x();
        lastY = p.y();
        lastZ = p.z();
        sinceFixS = 0;
    }

    private void forgetFixes() {
        hasFix = false;
        hasVelocity = false;
        vx = 0;
        vy = 0;
    }
}
