package org.starl.platforms.irobotcreate;

import org.starl.platforms.irobotcreate.control.CreateActuators;
import org.starl.platforms.irobotcreate.control.CreateKinematics;
import org.starl.runtime.geom.Angles;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.PlanarLengths;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.platform.WaypointTracker;

/**
 * The Create's way-point tracker (paper §3.1): a closed loop over the recorded pose that
 * uses only the Create's own commands, one at a time.
 *
 * <ul>
 *   <li>Within {@code arrivedWithinMm} of the way-point it stops, and holds until the robot
 *       is farther than {@code resumeBeyondMm} from it (hysteresis: sensor noise does not
 *       make a parked robot twitch).</li>
 *   <li>If the way-point is more than {@code turnInPlaceAboveRad} off the heading, it turns
 *       in place at {@code headingGainPerS × error}, at most {@code maxTurnRateRadPerS}.</li>
 *   <li>Otherwise it drives at {@code speedGainPerS × distance}, between
 *       {@code minSpeedMmPerS} and {@code cruiseSpeedMmPerS}, times the cosine of the heading
 *       error, and turns at {@code headingGainPerS × error}: a {@code curve} of radius
 *       speed / turn rate, or {@code straight} when that radius exceeds the Create's 2000 mm.
 *       The speed is lowered until the outer wheel is within 500 mm/s.</li>
 * </ul>
 * With {@code speedGainPerS / headingGainPerS < 1/2} the robot turns more tightly than the
 * arc through the way-point, so it never circles it. {@link #hold()} stops the robot.
 */
public final class CreateTracker implements WaypointTracker {

    /**
     * The tracker's gains and thresholds.
     *
     * @param cruiseSpeedMmPerS   top speed the tracker commands, mm/s (at most 500)
     * @param minSpeedMmPerS      slowest approach speed, mm/s, so the last millimetres do not take forever
     * @param speedGainPerS       approach speed per millimetre of distance, 1/s
     * @param headingGainPerS     turn rate per radian of heading error, 1/s
     * @param maxTurnRateRadPerS  fastest in-place turn, rad/s (the Create allows 500 / (axle / 2))
     * @param turnInPlaceAboveRad heading error beyond which the robot turns on the spot, rad
     * @param arrivedWithinMm     distance within which the robot stops, mm
     * @param resumeBeyondMm      distance beyond which a robot stopped at the way-point moves again, mm
     */
    public record Gains(double cruiseSpeedMmPerS, double minSpeedMmPerS, double speedGainPerS, double headingGainPerS,
                        double maxTurnRateRadPerS, double turnInPlaceAboveRad, double arrivedWithinMm,
                        double resumeBeyondMm) {

        /** The gains documented in docs/platforms.md. */
        public static final Gains DEFAULT = new Gains(400, 40, 1.5, 4.0, 2.5, 0.6, 15, 30);

        /** Checks the ranges. */
        public Gains {
            positive(cruiseSpeedMmPerS, "cruiseSpeedMmPerS");
            positive(minSpeedMmPerS, "minSpeedMmPerS");
            positive(speedGainPerS, "speedGainPerS");
            positive(headingGainPerS, "headingGainPerS");
            positive(maxTurnRateRadPerS, "maxTurnRateRadPerS");
            positive(arrivedWithinMm, "arrivedWithinMm");
            if (cruiseSpeedMmPerS > CreateKinematics.MAX_WHEEL_SPEED_MM_PER_S || minSpeedMmPerS > cruiseSpeedMmPerS) {
                throw new IllegalArgumentException("need minSpeedMmPerS <= cruiseSpeedMmPerS <= 500");
            }
            if (!(turnInPlaceAboveRad > 0 && turnInPlaceAboveRad < Math.PI / 2)) {
                throw new IllegalArgumentException("turnInPlaceAboveRad must be in (0, pi/2), was " + turnInPlaceAboveRad);
            }
            if (!(resumeBeyondMm >= arrivedWithinMm)) {
                throw new IllegalArgumentException("resumeBeyondMm must be at least arrivedWithinMm");
            }
        }

        private static void positive(double value, String name) {
            if (!(value > 0) || Double.isInfinite(value)) {
                throw new IllegalArgumentException(name + " must be a positive number, was " + value);
            }
        }
    }

    private final Gains gains;
    private final CreateKinematics kinematics;
    private final CreateActuators actuators;
    private final double maxTurnRateRadPerS;
    private final double referenceAheadMm;
    /** The way-point the robot has stopped at, or null while it is on its way. */
    private ItemPosition stoppedAt;

    /**
     * A tracker commanding {@code actuators} of a Create with {@code kinematics}.
     *
     * @param referenceAheadMm how far ahead of the axle lies the point whose velocity
     *                         {@link #followVelocity} steers
     */
    public CreateTracker(Gains gains, CreateKinematics kinematics, CreateActuators actuators, double referenceAheadMm) {
        if (!(referenceAheadMm > 0) || Double.isInfinite(referenceAheadMm)) {
            throw new IllegalArgumentException("referenceAheadMm must be a positive number, was " + referenceAheadMm);
        }
        this.referenceAheadMm = referenceAheadMm;
        this.gains = gains;
        this.kinematics = kinematics;
        this.actuators = actuators;
        this.maxTurnRateRadPerS = Math.min(gains.maxTurnRateRadPerS(), kinematics.maxTurnRateRadPerS());
    }

    /** The gains in use. */
    public Gains gains() {
        return gains;
    }

    @Override
    public void step(Pose current, ItemPosition waypoint, double dtS) {
        double dx = waypoint.x() - current.position().x();
        double dy = waypoint.y() - current.position().y();
        double distanceMm = PlanarLengths.length(dx, dy);
        if (stoppedAt != null && stoppedAt.equals(waypoint) && distanceMm <= gains.resumeBeyondMm()) {
            actuators.stop();
            return;
        }
        if (distanceMm <= gains.arrivedWithinMm()) {
            stoppedAt = waypoint;
            actuators.stop();
            return;
        }
        stoppedAt = null;
        double error = Angles.wrapRad(Math.atan2(dy, dx) - current.yawRad());
        double turnRate = gains.headingGainPerS() * error;
        if (Math.abs(error) > gains.turnInPlaceAboveRad()) {
            actuators.turn(CreateKinematics.clamp(turnRate, maxTurnRateRadPerS));
            return;
        }
        double speed = Math.max(gains.minSpeedMmPerS(), Math.min(gains.cruiseSpeedMmPerS(),
                gains.speedGainPerS() * distanceMm)) * Math.cos(error);
        if (Math.abs(turnRate) * CreateKinematics.MAX_RADIUS_MM <= speed) {
            actuators.straight(speed);
        } else {
            double radiusMm = speed / turnRate;
            actuators.curve(Math.min(speed, kinematics.curveSpeedLimit(radiusMm)), radiusMm);
        }
    }

    /**
     * Moves the point {@code referenceAheadMm} ahead of the axle at the velocity asked for
     * (feedback linearisation of the unicycle): that point's velocity is
     * {@code u·heading + L·ω·heading⊥}, so {@code u} is the velocity's part along the heading
     * and {@code ω} its part across, over L. The turn rate is capped at the tracker's, and the
     * speed lowered until the outer wheel is within 500 mm/s; backwards is allowed.
     */
    @Override
    public void followVelocity(Pose current, double vxMmPerS, double vyMmPerS, ItemPosition waypoint, double dtS) {
        stoppedAt = null;
        double cos = Math.cos(current.yawRad());
        double sin = Math.sin(current.yawRad());
        double speed = vxMmPerS * cos + vyMmPerS * sin;
        double turnRate = CreateKinematics.clamp((-vxMmPerS * sin + vyMmPerS * cos) / referenceAheadMm,
                maxTurnRateRadPerS);
        speed = CreateKinematics.clamp(speed, gains.cruiseSpeedMmPerS());
        if (Math.abs(turnRate) < 1e-3) {
            actuators.straight(speed);
        } else if (Math.abs(speed) < 1) {
            actuators.turn(turnRate);
        } else if (Math.abs(speed / turnRate) > CreateKinematics.MAX_RADIUS_MM) {
            actuators.straight(speed);
        } else {
            actuators.curve(speed, speed / turnRate);
        }
    }

    @Override
    public void hold() {
        stoppedAt = null;
        actuators.stop();
    }
}
