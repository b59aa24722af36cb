package org.starl.platforms.irobotcreate;

import org.starl.platforms.irobotcreate.control.CreateActuators;
import org.starl.platforms.irobotcreate.control.CreateKinematics;
import org.starl.runtime.geom.Angles;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.platform.Actuators;
import org.starl.runtime.platform.Disturbance;
import org.starl.runtime.platform.PlantModel;
import org.starl.runtime.random.RandomSource;

/**
 * The Create's dynamics: the unicycle of paper Table 2, {@code ẋ = v cos θ, ẏ = v sin θ,
 * θ̇ = a}, driven by two wheels {@code axle} apart, with the Create's limits
 * ({@link CreateKinematics}), a command latency, and optional noise on the wheel speeds.
 *
 * <p>A command takes effect {@code latencyS} after it is given (the serial link, the
 * firmware's control loop, the motors); until then the previous one holds. Between
 * changes the wheel speeds are constant, and the state is integrated exactly along the
 * arc, so the result does not depend on the step size: the simulator steps every 10 ms,
 * the planner every control period, and both see the same robot (without noise). The
 * wind of a {@link Disturbance} does not move a ground robot.
 *
 * <p>Noise, when {@code wheelSpeedNoise > 0}, scales each wheel's speed for one step by
 * {@code 1 + wheelSpeedNoise · N(0, 1)}, drawn from the source handed to {@link #step};
 * the two draws are made every step whether or not the robot moves, so the sequence of
 * draws depends on the number of steps only. {@link IRobotCreate#newPlant} gives noise-free
 * models (the planner simulates them); noisy ones are made with this class's constructor.
 */
public final class CreateModel implements PlantModel, CreateActuators {

    /**
     * The physical settings of a model.
     *
     * @param axleMm          distance between the wheels
     * @param latencyS        delay from a command to its effect, seconds (0 = at once)
     * @param wheelSpeedNoise relative standard deviation of each wheel's speed per step (0 = none)
     */
    public record Settings(double axleMm, double latencyS, double wheelSpeedNoise) {
        /** A Create 1 (axle 258 mm) answering a command after 20 ms, without noise. */
        public static final Settings CREATE_1 = new Settings(CreateKinematics.CREATE_1_AXLE_MM, 0.02, 0);
        /** A Create 2 (axle 235 mm) answering a command after 20 ms, without noise. */
        public static final Settings CREATE_2 = new Settings(CreateKinematics.CREATE_2_AXLE_MM, 0.02, 0);

        /** Checks the ranges. */
        public Settings {
            if (!(axleMm > 0) || !(latencyS >= 0) || !(wheelSpeedNoise >= 0)
                    || Double.isInfinite(axleMm) || Double.isInfinite(latencyS) || Double.isInfinite(wheelSpeedNoise)) {
                throw new IllegalArgumentException("axleMm must be positive, latencyS and wheelSpeedNoise non-negative");
            }
        }

        /** The same settings with another latency. */
        public Settings withLatency(double newLatencyS) {
            return new Settings(axleMm, newLatencyS, wheelSpeedNoise);
        }

        /** The same settings with wheel-speed noise. */
        public Settings withNoise(double newWheelSpeedNoise) {
            return new Settings(axleMm, latencyS, newWheelSpeedNoise);
        }
    }

    private final Settings settings;
    private final CreateKinematics kinematics;
    /**
     * The commands on their way, oldest first: the wheel speeds each sets, from model time
     * {@code pendingAtS} on; {@code pendingCount} of them from {@code pendingHead}, in a ring.
     * Primitive arrays, not a queue of objects: the planner copies and steps models by the
     * million, and a command seldom waits behind more than one other.
     */
    private double[] pendingAtS;
    private double[] pendingLeftMmPerS;
    private double[] pendingRightMmPerS;
    private int pendingHead;
    private int pendingCount;
    private double x;
    private double y;
    private final double z;
    private double theta;
    private double leftMmPerS;
    private double rightMmPerS;
    private double timeS;
    private double leftTravelMm;
    private double rightTravelMm;
    /**
     * The last angle whose sine and cosine {@link #advance} took, and them: an arc ends at the
     * heading the next one starts from, and the same angle (to the bit: not -0 for 0) gives the same bits.
     */
    private double trigAngleRad = Double.NaN;
    private double trigSin;
    private double trigCos;

    /** A model at rest at {@code start} (its z kept, its pitch and roll ignored). */
    public CreateModel(Settings settings, Pose start) {
        this.settings = settings;
        this.kinematics = new CreateKinematics(settings.axleMm());
        this.x = start.position().x();
        this.y = start.position().y();
        this.z = start.position().z();
        this.theta = Angles.wrapRad(start.yawRad());
        this.pendingAtS = new double[INITIAL_PENDING];
        this.pendingLeftMmPerS = new double[INITIAL_PENDING];
        this.pendingRightMmPerS = new double[INITIAL_PENDING];
    }

    private static final int INITIAL_PENDING = 4;

    private CreateModel(CreateModel other) {
        this.settings = other.settings;
        this.kinematics = other.kinematics;
        int capacity = Math.max(INITIAL_PENDING, other.pendingCount);
        this.pendingAtS = new double[capacity];
        this.pendingLeftMmPerS = new double[capacity];
        this.pendingRightMmPerS = new double[capacity];
        for (int i = 0; i < other.pendingCount; i++) {
            int from = (other.pendingHead + i) % other.pendingAtS.length;
            this.pendingAtS[i] = other.pendingAtS[from];
            this.pendingLeftMmPerS[i] = other.pendingLeftMmPerS[from];
            this.pendingRightMmPerS[i] = other.pendingRightMmPerS[from];
        }
        this.pendingCount = other.pendingCount;
        this.x = other.x;
        this.y = other.y;
        this.z = other.z;
        this.theta = other.theta;
        this.leftMmPerS = other.leftMmPerS;
        this.rightMmPerS = other.rightMmPerS;
        this.timeS = other.timeS;
        this.leftTravelMm = other.leftTravelMm;
        this.rightTravelMm = other.rightTravelMm;
        this.trigAngleRad = other.trigAngleRad;
        this.trigSin = other.trigSin;
        this.trigCos = other.trigCos;
    }

    /** The settings this model was made with. */
    public Settings settings() {
        return settings;
    }

    /** The command-to-wheels mapping of this model. */
    public CreateKinematics kinematics() {
        return kinematics;
    }

    // ---- commands -----------------------------------------------------------------------

    @Override
    public void straight(double speedMmPerS) {
        command(kinematics.straight(speedMmPerS));
    }

    @Override
    public void turn(double rateRadPerS) {
        command(kinematics.turn(rateRadPerS));
    }

    @Override
    public void curve(double speedMmPerS, double radiusMm) {
        command(kinematics.curve(speedMmPerS, radiusMm));
    }

    @Override
    public void stop() {
        command(CreateKinematics.Wheels.STOPPED);
    }

    /** Sets the wheel speeds directly, each clamped to ±500 mm/s: the Open Interface's Drive Direct. */
    public void driveWheels(double leftSpeedMmPerS, double rightSpeedMmPerS) {
        command(new CreateKinematics.Wheels(CreateKinematics.clampSpeed(leftSpeedMmPerS),
                CreateKinematics.clampSpeed(rightSpeedMmPerS)));
    }

    private void command(CreateKinematics.Wheels wheels) {
        if (settings.latencyS() == 0) {
            leftMmPerS = wheels.leftMmPerS();
            rightMmPerS = wheels.rightMmPerS();
        } else {
            enqueue(timeS + settings.latencyS(), wheels.leftMmPerS(), wheels.rightMmPerS());
        }
    }

    private void enqueue(double atS, double left, double right) {
        if (pendingCount == pendingAtS.length) {
            int capacity = pendingAtS.length * 2;
            double[] at = new double[capacity];
            double[] l = new double[capacity];
            double[] r = new double[capacity];
            for (int i = 0; i < pendingCount; i++) {
                int from = (pendingHead + i) % pendingAtS.length;
                at[i] = pendingAtS[from];
                l[i] = pendingLeftMmPerS[from];
                r[i] = pendingRightMmPerS[from];
            }
            pendingAtS = at;
            pendingLeftMmPerS = l;
            pendingRightMmPerS = r;
            pendingHead = 0;
        }
        int slot = (pendingHead + pendingCount) % pendingAtS.length;
        pendingAtS[slot] = atS;
        pendingLeftMmPerS[slot] = left;
        pendingRightMmPerS[slot] = right;
        pendingCount++;
    }

    // ---- the plant ----------------------------------------------------------------------

    @Override
    public Pose pose() {
        return Pose.of(x, y, z, theta);
    }

    @Override
    public double xMm() {
        return x;
    }

    @Override
    public double yMm() {
        return y;
    }

    @Override
    public double zMm() {
        return z;
    }

    @Override
    public double yawRad() {
        return theta;
    }

    /** The faster wheel's speed over ground, mm/s: zero exactly when the robot is at rest (a robot turning in place is not). */
    @Override
    public double speedMmPerS() {
        return Math.max(Math.abs(leftMmPerS), Math.abs(rightMmPerS));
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
        double leftFactor = 1;
        double rightFactor = 1;
        if (settings.wheelSpeedNoise() > 0) {
            leftFactor = 1 + settings.wheelSpeedNoise() * noise.nextGaussian();
            rightFactor = 1 + settings.wheelSpeedNoise() * noise.nextGaussian();
        }
        double endS = timeS + dtS;
        while (pendingCount > 0 && pendingAtS[pendingHead] <= endS) {
            double atS = pendingAtS[pendingHead];
            advance(atS - timeS, leftFactor, rightFactor);
            timeS = Math.max(timeS, atS);
            leftMmPerS = pendingLeftMmPerS[pendingHead];
            rightMmPerS = pendingRightMmPerS[pendingHead];
            pendingHead = (pendingHead + 1) % pendingAtS.length;
            pendingCount--;
        }
        advance(endS - timeS, leftFactor, rightFactor);
        timeS = endS;
    }

    /** Moves along the arc of the current wheel speeds for {@code dtS}. */
    private void advance(double dtS, double leftFactor, double rightFactor) {
        if (!(dtS > 0)) {
            return;
        }
        double left = leftMmPerS * leftFactor;
        double right = rightMmPerS * rightFactor;
        double v = (left + right) / 2;
        double omega = (right - left) / settings.axleMm();
        double dTheta = omega * dtS;
        if (Math.abs(dTheta) < 1e-9) {
            x += v * dtS * Math.cos(theta + dTheta / 2);
            y += v * dtS * Math.sin(theta + dTheta / 2);
        } else {
            double r = v / omega;
            if (Double.doubleToRawLongBits(theta) != Double.doubleToRawLongBits(trigAngleRad)) {
                trigAngleRad = theta;
                trigSin = Math.sin(theta);
                trigCos = Math.cos(theta);
            }
            double endAngle = theta + dTheta;
            double endSin = Math.sin(endAngle);
            double endCos = Math.cos(endAngle);
            x += r * (endSin - trigSin);
            y -= r * (endCos - trigCos);
            trigAngleRad = endAngle;
            trigSin = endSin;
            trigCos = endCos;
        }
        theta = Angles.wrapRad(theta + dTheta);
        leftTravelMm += left * dtS;
        rightTravelMm += right * dtS;
    }

    /** Stops the robot at {@code pose}, as a bump would: the wheels stop and commands on their way are lost. */
    @Override
    public void haltAt(Pose pose) {
        x = pose.position().x();
        y = pose.position().y();
        theta = Angles.wrapRad(pose.yawRad());
        leftMmPerS = 0;
        rightMmPerS = 0;
        pendingHead = 0;
        pendingCount = 0;
    }

    @Override
    public CreateModel copy() {
        return new CreateModel(this);
    }

    // ---- what the wheels did, for the fake Create's sensors ------------------------------

    /** The left wheel's speed now (the command in effect), mm/s. */
    public double leftWheelMmPerS() {
        return leftMmPerS;
    }

    /** The right wheel's speed now (the command in effect), mm/s. */
    public double rightWheelMmPerS() {
        return rightMmPerS;
    }

    /** How far the left wheel has rolled since the model was made, mm (backwards negative). */
    public double leftTravelMm() {
        return leftTravelMm;
    }

    /** How far the right wheel has rolled since the model was made, mm (backwards negative). */
    public double rightTravelMm() {
        return rightTravelMm;
    }

    /** Seconds this model has been stepped. */
    public double timeS() {
        return timeS;
    }
}
