package org.starl.platforms.ardrone2;

import org.starl.platforms.ardrone2.control.DroneControl;
import org.starl.platforms.ardrone2.control.DroneLimits;
import org.starl.platforms.ardrone2.control.FlightState;
import org.starl.runtime.geom.Angles;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.platform.Actuators;
import org.starl.runtime.platform.Disturbance;
import org.starl.runtime.platform.PlantModel;
import org.starl.runtime.random.RandomSource;

/**
 * The AR.Drone 2.0 as a plant: paper Table 2 made dimensionally consistent, with the
 * firmware's flight states and limits, ground contact and wind.
 *
 * <p>State (world axes, z up, millimetres, seconds, radians): position x, y, z; velocity
 * vx, vy, vz; yaw ψ (counter-clockwise from +x) and its rate r; pitch θ and roll φ in the
 * drone's sign conventions (θ &lt; 0 nose down, φ &gt; 0 right side down). Dynamics:
 * <pre>
 *   a_z    = (gaz − vz) / τ_z                       the firmware's climb-rate loop
 *   thrust = M (g + a_z) / (cos φ cos θ)            Table 2's (gaz + 10) / (cos φ cos θ), in newtons
 *   a_fwd  = −(g + a_z) tan θ,   a_right = (g + a_z) tan φ / cos θ     thrust / M, resolved in the body
 *   v̇x     = a_fwd cos ψ + a_right sin ψ + (c/M)(wx − vx)
 *   v̇y     = a_fwd sin ψ − a_right cos ψ + (c/M)(wy − vy)
 *   v̇z     = a_z + (c_z/M)(wz − vz)
 *   θ̇ = (θ_ref − θ)/τ_att,  φ̇ = (φ_ref − φ)/τ_att,  ψ̇ = r,  ṙ = (r_ref − r)/τ_ψ
 * </pre>
 * where w is the wind and c the linear drag of {@link Airframe}: wind acts as the drag force
 * of the air moving past the drone. The horizontal terms are Table 2's x and y rows with the
 * thrust vector rotated consistently (z up, yaw counter-clockwise); Table 2's ż = gaz is the
 * limit τ_z → 0. References are clamped to the {@link DroneLimits}, so the first-order
 * responses never leave them.
 *
 * <p>Flight states: landed until {@link #takeOff()}; taking off spins up for
 * {@link Airframe#spinUpS()} on the ground, then climbs to {@link Airframe#takeOffAltitudeMm()}
 * and hovers. Hovering, the firmware holds zero ground speed (as the real one does with its
 * down-looking camera) and the altitude, so wind makes a hovering drone drift slowly.
 * Landing descends at {@link Airframe#landingSpeedMmPerS()} to the ground. The ground is at
 * the start's height for a drone that starts landed; the drone cannot go below it.
 *
 * <p>Integrated with a fixed-step fourth-order Runge–Kutta scheme, steps of at most 30 ms
 * (longer steps are split). Modes change between steps.
 *
 * <p>One concept in one class, though long: the flight states and the dynamics they switch
 * are one plant, and a good part of the length is the model written out above.
 */
public final class DroneModel implements PlantModel, DroneControl {
    /** Standard gravity, mm/s². */
    public static final double G_MM_PER_S2 = 9806.65;
    /** A start higher than this above z = 0 begins hovering there; lower, it begins landed. */
    public static final double AIRBORNE_ABOVE_MM = 100;
    /** Longest integration step; longer calls of {@link #step} are split. */
    static final double MAX_STEP_S = 0.03;
    /** Take-off ends (hovering) this close below the take-off altitude. */
    static final double TAKE_OFF_DONE_MM = 30;
    /** Take-off ends after this long climbing even if the altitude was not reached (a downdraught). */
    static final double TAKE_OFF_CLIMB_LIMIT_S = 8;

    static final int X = 0;
    static final int Y = 1;
    static final int Z = 2;
    static final int VX = 3;
    static final int VY = 4;
    static final int VZ = 5;
    static final int YAW = 6;
    static final int YAW_RATE = 7;
    static final int PITCH = 8;
    static final int ROLL = 9;
    /** Length of the state vector. */
    public static final int DIMENSION = 10;

    private final Airframe airframe;
    private final DroneLimits limits;
    private final Integrator integrator;
    private final Dynamics dynamics = new Dynamics();
    private final double[] y = new double[DIMENSION];
    private FlightState state;
    private double groundZ;
    private double takeOffElapsedS;
    private double pitchRef;
    private double rollRef;
    private double yawRateRef;
    private double gazRef;
    private double windX;
    private double windY;
    private double windZ;

    /**
     * A drone at rest at {@code start}, landed there if it is at most
     * {@link #AIRBORNE_ABOVE_MM} above z = 0 (the ground is then at the start's height, or 0
     * if the start is below it), hovering there otherwise.
     */
    public DroneModel(Airframe airframe, DroneLimits limits, Pose start, Integrator integrator) {
        this.airframe = airframe;
        this.limits = limits;
        this.integrator = integrator;
        double z = start.position().z();
        if (z > AIRBORNE_ABOVE_MM) {
            state = FlightState.HOVERING;
            groundZ = 0;
        } else {
            state = FlightState.LANDED;
            groundZ = Math.max(0, z);
            z = groundZ;
        }
        y[X] = start.position().x();
        y[Y] = start.position().y();
        y[Z] = z;
        y[YAW] = Angles.wrapRad(start.yawRad());
    }

    /** A drone with the hand-rolled RK4 integrator. */
    public DroneModel(Airframe airframe, DroneLimits limits, Pose start) {
        this(airframe, limits, start, new Rk4Integrator(DIMENSION));
    }

    private DroneModel(DroneModel other) {
        this.airframe = other.airframe;
        this.limits = other.limits;
        this.integrator = other.integrator.copy();
        System.arraycopy(other.y, 0, y, 0, DIMENSION);
        this.state = other.state;
        this.groundZ = other.groundZ;
        this.takeOffElapsedS = other.takeOffElapsedS;
        this.pitchRef = other.pitchRef;
        this.rollRef = other.rollRef;
        this.yawRateRef = other.yawRateRef;
        this.gazRef = other.gazRef;
    }

    // ---- PlantModel -----------------------------------------------------------------------

    @Override
    public Pose pose() {
        return Pose.of(y[X], y[Y], y[Z], y[YAW]);
    }

    @Override
    public double xMm() {
        return y[X];
    }

    @Override
    public double yMm() {
        return y[Y];
    }

    @Override
    public double zMm() {
        return y[Z];
    }

    @Override
    public double yawRad() {
        return y[YAW];
    }

    @Override
    public double speedMmPerS() {
        return Math.sqrt(y[VX] * y[VX] + y[VY] * y[VY] + y[VZ] * y[VZ]);
    }

    @Override
    public Actuators actuators() {
        return this;
    }

    @Override
    public void step(double dtS, Disturbance disturbance, RandomSource noise) {
        if (!(dtS > 0)) {
            return;
        }
        windX = disturbance.windXMmPerS();
        windY = disturbance.windYMmPerS();
        windZ = disturbance.windZMmPerS();
        int pieces = Math.max(1, (int) Math.ceil(dtS / MAX_STEP_S - 1e-9));
        double h = dtS / pieces;
        for (int i = 0; i < pieces; i++) {
            substep(h, noise);
        }
    }

    @Override
    public void haltAt(Pose pose) {
        y[X] = pose.position().x();
        y[Y] = pose.position().y();
        y[Z] = Math.max(groundZ, pose.position().z());
        y[YAW] = Angles.wrapRad(pose.yawRad());
        y[VX] = 0;
        y[VY] = 0;
        y[VZ] = 0;
        // A bump stops the hull, not the rotors: the attitude is kept, so a drone held against a wall by
        // the wind can still tilt away from it (levelling it at every bump glued it to the wall for good).
    }

    @Override
    public DroneModel copy() {
        return new DroneModel(this);
    }

    // ---- DroneControl ---------------------------------------------------------------------

    @Override
    public void takeOff() {
        if (state == FlightState.LANDED) {
            state = FlightState.TAKING_OFF;
            takeOffElapsedS = 0;
            zeroReferences();
        }
    }

    @Override
    public void land() {
        if (state == FlightState.TAKING_OFF || state.acceptsFlightCommands()) {
            state = FlightState.LANDING;
            zeroReferences();
        }
    }

    @Override
    public void hover() {
        if (state == FlightState.FLYING) {
            state = FlightState.HOVERING;
        }
        if (state == FlightState.HOVERING) {
            zeroReferences();
        }
    }

    @Override
    public void setYawSpeed(double yawRateRadPerS) {
        if (fly()) {
            yawRateRef = DroneLimits.clamp(yawRateRadPerS, limits.maxYawRateRadPerS());
        }
    }

    @Override
    public void setPitch(double pitchRad) {
        if (fly()) {
            pitchRef = DroneLimits.clamp(pitchRad, limits.maxTiltRad());
        }
    }

    @Override
    public void setRoll(double rollRad) {
        if (fly()) {
            rollRef = DroneLimits.clamp(rollRad, limits.maxTiltRad());
        }
    }

    @Override
    public void setGaz(double verticalSpeedMmPerS) {
        if (fly()) {
            gazRef = DroneLimits.clamp(verticalSpeedMmPerS, limits.maxVerticalSpeedMmPerS());
        }
    }

    @Override
    public FlightState flightState() {
        return state;
    }

    @Override
    public DroneLimits limits() {
        return limits;
    }

    /** Cuts the motors, as the emergency bit of {@code AT*REF} does: the drone falls. */
    public void cutMotors() {
        state = FlightState.EMERGENCY;
        zeroReferences();
    }

    /** Leaves the emergency state once on the ground; does nothing otherwise. */
    public void resetEmergency() {
        if (state == FlightState.EMERGENCY && y[Z] <= groundZ) {
            touchDown(FlightState.LANDED);
        }
    }

    // ---- readings (what navdata reports) --------------------------------------------------

    /** Pitch, rad, negative nose down. */
    public double pitchRad() {
        return y[PITCH];
    }

    /** Roll, rad, positive right side down. */
    public double rollRad() {
        return y[ROLL];
    }

    /** Yaw rate, rad/s, counter-clockwise positive. */
    public double yawRateRadPerS() {
        return y[YAW_RATE];
    }

    /** Velocity along world x, mm/s. */
    public double velocityXMmPerS() {
        return y[VX];
    }

    /** Velocity along world y, mm/s. */
    public double velocityYMmPerS() {
        return y[VY];
    }

    /** Velocity along world z, mm/s. */
    public double velocityZMmPerS() {
        return y[VZ];
    }

    /** Height above the ground, mm: what the ultrasound altimeter reads. */
    public double altitudeMm() {
        return y[Z] - groundZ;
    }

    /** The model's constants. */
    public Airframe airframe() {
        return airframe;
    }

    // ---- internals ------------------------------------------------------------------------

    private boolean fly() {
        if (state.acceptsFlightCommands()) {
            state = FlightState.FLYING;
            return true;
        }
        return false;
    }

    private void zeroReferences() {
        pitchRef = 0;
        rollRef = 0;
        yawRateRef = 0;
        gazRef = 0;
    }

    private void substep(double h, RandomSource noise) {
        switch (state) {
            case LANDED:
                return;
            case TAKING_OFF:
                takeOffElapsedS += h;
                if (takeOffElapsedS <= airframe.spinUpS()) {
                    return;
                }
                integrate(h, noise);
                if (y[Z] - groundZ >= airframe.takeOffAltitudeMm() - TAKE_OFF_DONE_MM
                        || takeOffElapsedS > airframe.spinUpS() + TAKE_OFF_CLIMB_LIMIT_S) {
                    state = FlightState.HOVERING;
                }
                return;
            case LANDING:
                integrate(h, noise);
                if (y[Z] <= groundZ) {
                    touchDown(FlightState.LANDED);
                }
                return;
            case EMERGENCY:
                if (y[Z] > groundZ) {
                    integrate(h, noise);
                    if (y[Z] <= groundZ) {
                        touchDown(FlightState.EMERGENCY);
                    }
                }
                return;
            default:
                integrate(h, noise);
        }
    }

    private void integrate(double h, RandomSource noise) {
        integrator.step(dynamics, y, h);
        double sigma = airframe.accelerationNoiseMmPerS2();
        if (sigma > 0) {
            double scale = sigma * Math.sqrt(h);
            y[VX] += scale * noise.nextGaussian();
            y[VY] += scale * noise.nextGaussian();
        }
        if (y[Z] < groundZ) {
            y[Z] = groundZ;
            y[VZ] = Math.max(0, y[VZ]);
        }
        y[YAW] = Angles.wrapRad(y[YAW]);
    }

    private void touchDown(FlightState next) {
        state = next;
        y[Z] = groundZ;
        y[VX] = 0;
        y[VY] = 0;
        y[VZ] = 0;
        y[YAW_RATE] = 0;
        y[PITCH] = 0;
        y[ROLL] = 0;
        zeroReferences();
    }

    /** Table 2 under the current mode, references and wind. */
    private final class Dynamics implements Derivatives {
        @Override
        public int dimension() {
            return DIMENSION;
        }

        @Override
        public void compute(double[] s, double[] d) {
            double cosYaw = Math.cos(s[YAW]);
            double sinYaw = Math.sin(s[YAW]);
            double dragPerS = airframe.horizontalDragPerS();
            double verticalDragPerS = airframe.verticalDragPerS();
            d[X] = s[VX];
            d[Y] = s[VY];
            d[Z] = s[VZ];
            d[YAW] = s[YAW_RATE];
            double pitch = s[PITCH];
            double roll = s[ROLL];
            if (state == FlightState.EMERGENCY) {
                d[VX] = dragPerS * (windX - s[VX]);
                d[VY] = dragPerS * (windY - s[VY]);
                d[VZ] = -G_MM_PER_S2 + verticalDragPerS * (windZ - s[VZ]);
                d[YAW_RATE] = 0;
                d[PITCH] = 0;
                d[ROLL] = 0;
                return;
            }
            double thetaRef;
            double phiRef;
            double rRef;
            double vzRef;
            if (state == FlightState.FLYING) {
                thetaRef = pitchRef;
                phiRef = rollRef;
                rRef = yawRateRef;
                vzRef = gazRef;
            } else {
                // The firmware's hover: tilt against the ground speed, no yaw, a climb rate of its own.
                double gain = airframe.hoverSpeedGainPerS();
                double ax = -gain * s[VX];
                double ay = -gain * s[VY];
                double forward = ax * cosYaw + ay * sinYaw;
                double right = ax * sinYaw - ay * cosYaw;
                double maxTilt = limits.maxTiltRad();
                thetaRef = DroneLimits.clamp(-Math.atan(forward / G_MM_PER_S2), maxTilt);
                phiRef = DroneLimits.clamp(Math.atan(right * Math.cos(thetaRef) / G_MM_PER_S2), maxTilt);
                rRef = 0;
                vzRef = firmwareClimbRate(s[Z]);
            }
            double az = (vzRef - s[VZ]) / airframe.verticalSpeedTimeConstantS();
            double lift = G_MM_PER_S2 + az;
            double forward = -lift * Math.tan(pitch);
            double right = lift * Math.tan(roll) / Math.cos(pitch);
            d[VX] = forward * cosYaw + right * sinYaw + dragPerS * (windX - s[VX]);
            d[VY] = forward * sinYaw - right * cosYaw + dragPerS * (windY - s[VY]);
            d[VZ] = az + verticalDragPerS * (windZ - s[VZ]);
            d[YAW_RATE] = (rRef - s[YAW_RATE]) / airframe.yawRateTimeConstantS();
            d[PITCH] = (thetaRef - pitch) / airframe.attitudeTimeConstantS();
            d[ROLL] = (phiRef - roll) / airframe.attitudeTimeConstantS();
        }

        private double firmwareClimbRate(double z) {
            if (state == FlightState.TAKING_OFF) {
                double toClimb = groundZ + airframe.takeOffAltitudeMm() - z;
                return Math.max(0, Math.min(limits.maxVerticalSpeedMmPerS(), airframe.takeOffClimbGainPerS() * toClimb));
            }
            if (state == FlightState.LANDING) {
                return -Math.min(airframe.landingSpeedMmPerS(), limits.maxVerticalSpeedMmPerS());
            }
            return 0;
        }
    }
}
