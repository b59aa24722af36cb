package org.starl.platforms.irobotcreate.control;

/**
 * How the Create's commands become wheel speeds, and its limits: the one mapping that the
 * plant model, the driver and the fake Create share, so that a command means the same to all.
 * A differential drive: the centre moves at the wheels' mean speed and turns at their
 * difference over the axle length.
 */
public final class CreateKinematics {
    /** The fastest a wheel turns (and the centre moves), mm/s: the Open Interface's limit. */
    public static final double MAX_WHEEL_SPEED_MM_PER_S = 500;
    /** The largest turn radius a Drive command takes, mm; beyond it only "straight" remains. */
    public static final double MAX_RADIUS_MM = 2000;
    /** The smallest curve radius, mm: 0 and ±1 are not curves in the Open Interface (±1 turns in place). */
    public static final double MIN_CURVE_RADIUS_MM = 2;
    /** Distance between the wheels of a Create 1, mm. */
    public static final double CREATE_1_AXLE_MM = 258;
    /** Distance between the wheels of a Create 2, mm. */
    public static final double CREATE_2_AXLE_MM = 235;

    private final double axleMm;

    /** The kinematics of a Create whose wheels are {@code axleMm} apart. */
    public CreateKinematics(double axleMm) {
        if (!(axleMm > 0) || Double.isInfinite(axleMm)) {
            throw new IllegalArgumentException("axleMm must be a positive number, was " + axleMm);
        }
        this.axleMm = axleMm;
    }

    /** The distance between the wheels, mm. */
    public double axleMm() {
        return axleMm;
    }

    /** The fastest in-place turn, rad/s: both wheels at full speed, in opposite directions. */
    public double maxTurnRateRadPerS() {
        return MAX_WHEEL_SPEED_MM_PER_S / (axleMm / 2);
    }

    /** Left and right wheel speeds, mm/s (forward positive). */
    public record Wheels(double leftMmPerS, double rightMmPerS) {
        /** Both wheels still. */
        public static final Wheels STOPPED = new Wheels(0, 0);
    }

    /** {@code speedMmPerS} clamped to ±500 mm/s. */
    public static double clampSpeed(double speedMmPerS) {
        return clamp(speedMmPerS, MAX_WHEEL_SPEED_MM_PER_S);
    }

    /** Wheels for {@link CreateActuators#straight}. */
    public Wheels straight(double speedMmPerS) {
        double v = clampSpeed(speedMmPerS);
        return new Wheels(v, v);
    }

    /** The wheel speed, mm/s, that turns in place at {@code rateRadPerS} (clamped to 500). */
    public double inPlaceWheelSpeed(double rateRadPerS) {
        return Math.min(MAX_WHEEL_SPEED_MM_PER_S, Math.abs(rateRadPerS) * axleMm / 2);
    }

    /** Wheels for {@link CreateActuators#turn}: counter-clockwise positive. */
    public Wheels turn(double rateRadPerS) {
        double wheel = Math.copySign(inPlaceWheelSpeed(rateRadPerS), rateRadPerS);
        return new Wheels(-wheel, wheel);
    }

    /** {@code radiusMm} clamped to 2..2000 mm in magnitude, keeping its sign (0 counts as positive, NaN as 2000). */
    public static double clampRadius(double radiusMm) {
        if (Double.isNaN(radiusMm)) {
            return MAX_RADIUS_MM;
        }
        double magnitude = Math.max(MIN_CURVE_RADIUS_MM, Math.min(MAX_RADIUS_MM, Math.abs(radiusMm)));
        return radiusMm < 0 ? -magnitude : magnitude;
    }

    /**
     * The fastest the centre may move on an arc of {@code radiusMm} with the outer wheel within
     * 500 mm/s: the outer wheel runs {@code 1 + axle / (2 |r|)} times faster than the centre.
     */
    public double curveSpeedLimit(double radiusMm) {
        return MAX_WHEEL_SPEED_MM_PER_S / (1 + axleMm / (2 * Math.abs(clampRadius(radiusMm))));
    }

    /** Wheels for {@link CreateActuators#curve}: radius clamped, speed lowered to keep the outer wheel in range. */
    public Wheels curve(double speedMmPerS, double radiusMm) {
        double r = clampRadius(radiusMm);
        double v = clamp(speedMmPerS, curveSpeedLimit(r));
        double halfAxleOverR = axleMm / (2 * r);
        // Clamped again: v at the limit times (1 + axle / 2r) may round a hair past 500.
        return new Wheels(clampSpeed(v * (1 - halfAxleOverR)), clampSpeed(v * (1 + halfAxleOverR)));
    }

    /** The centre's speed, mm/s, for {@code wheels}. */
    public static double speedOf(Wheels wheels) {
        return (wheels.leftMmPerS() + wheels.rightMmPerS()) / 2;
    }

    /** The turn rate, rad/s counter-clockwise, for {@code wheels}. */
    public double turnRateOf(Wheels wheels) {
        return (wheels.rightMmPerS() - wheels.leftMmPerS()) / axleMm;
    }

    /** {@code value} within ±{@code limit}; NaN, no command at all, gives 0. */
    public static double clamp(double value, double limit) {
        if (Double.isNaN(value)) {
            return 0;
        }
        return Math.max(-limit, Math.min(limit, value));
    }
}
