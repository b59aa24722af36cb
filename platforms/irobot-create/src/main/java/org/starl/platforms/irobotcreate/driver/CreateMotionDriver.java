package org.starl.platforms.irobotcreate.driver;

import org.starl.platforms.irobotcreate.control.CreateActuators;
import org.starl.platforms.irobotcreate.control.CreateKinematics;

/**
 * The Open Interface commands that move a real (or fake) Create: its modes and its wheels.
 *
 * <p>As {@link CreateActuators} it maps the tracker's commands onto Drive commands with the
 * same kinematics as the plant model: {@code straight} is radius 0x8000, {@code turn} is the
 * in-place radius ±1 with both wheels at {@code |rate| × axle / 2}, {@code curve} is the
 * radius itself with the speed lowered until the outer wheel is within 500 mm/s. Values are
 * rounded to whole mm/s and mm. Every method writes one command to the {@link OiCommandPort}
 * and throws {@link java.io.UncheckedIOException} if the link fails.
 */
public final class CreateMotionDriver implements CreateActuators {
    private final OiCommandPort commands;
    private final CreateKinematics kinematics;

    /** Drives a Create with {@code kinematics} through {@code commands}. */
    public CreateMotionDriver(OiCommandPort commands, CreateKinematics kinematics) {
        this.commands = commands;
        this.kinematics = kinematics;
    }

    /** The kinematics the driver maps commands with. */
    public CreateKinematics kinematics() {
        return kinematics;
    }

    // ---- modes --------------------------------------------------------------------------

    /** Start: the Open Interface listens, in passive mode. */
    public void start() {
        commands.write(OpenInterface.start());
    }

    /** Safe mode: drive commands move the robot; a wheel drop or cliff stops it. */
    public void safe() {
        commands.write(OpenInterface.safe());
    }

    /** Full mode: drive commands move the robot, no safety reflexes. */
    public void full() {
        commands.write(OpenInterface.full());
    }

    /** Start, then safe mode: what a program does first. */
    public void startSafe() {
        commands.write(concat(OpenInterface.start(), OpenInterface.safe()));
    }

    // ---- motion -------------------------------------------------------------------------

    @Override
    public void straight(double speedMmPerS) {
        commands.write(OpenInterface.driveStraight((int) Math.round(CreateKinematics.clampSpeed(speedMmPerS))));
    }

    @Override
    public void turn(double rateRadPerS) {
        int wheel = (int) Math.round(kinematics.inPlaceWheelSpeed(rateRadPerS));
        commands.write(wheel == 0 ? OpenInterface.driveStraight(0)
                : OpenInterface.driveTurnInPlace(wheel, rateRadPerS > 0));
    }

    @Override
    public void curve(double speedMmPerS, double radiusMm) {
        int radius = (int) Math.round(CreateKinematics.clampRadius(radiusMm));
        double speed = CreateKinematics.clamp(speedMmPerS, kinematics.curveSpeedLimit(radius));
        commands.write(OpenInterface.drive((int) Math.round(speed), radius));
    }

    @Override
    public void stop() {
        commands.write(OpenInterface.driveStraight(0));
    }

    /** Sets the wheel speeds directly (Drive Direct), each clamped to ±500 mm/s. */
    public void driveWheels(double leftMmPerS, double rightMmPerS) {
        commands.write(OpenInterface.driveDirect((int) Math.round(rightMmPerS), (int) Math.round(leftMmPerS)));
    }

    /** Sends {@code bytes} as they are: any Open Interface command this class has no method for. */
    public void send(byte[] bytes) {
        commands.write(bytes);
    }

    private static byte[] concat(byte[] a, byte[] b) {
        byte[] both = new byte[a.length + b.length];
        System.arraycopy(a, 0, both, 0, a.length);
        System.arraycopy(b, 0, both, a.length, b.length);
        return both;
    }
}
