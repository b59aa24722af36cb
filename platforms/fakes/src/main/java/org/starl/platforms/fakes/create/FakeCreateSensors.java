package org.starl.platforms.fakes.create;

import org.starl.platforms.irobotcreate.CreateModel;
import org.starl.platforms.irobotcreate.driver.SensorPacket;

/**
 * What the fake Create's body senses: bumpers and wheel drops, distance and angle since they
 * were last read, the battery, the wheel encoders. The interface's own packets (mode,
 * requested speeds, stream size) are {@link FakeCreate}'s.
 *
 * <p>Distance and angle count what the wheels did since they were last read, in whole mm and
 * degrees; the fractions are carried over to the next read, so the reads add up to the
 * model's motion. Encoder counts are the wheels' travel at {@link FakeCreate#MM_PER_ENCODER_COUNT},
 * a 16-bit counter. Not thread-safe: the fake Create calls it under its own lock.
 */
final class FakeCreateSensors {
    private final CreateModel model;
    private double unreportedDistanceMm;
    private double unreportedAngleDeg;
    private double lastLeftTravelMm;
    private double lastRightTravelMm;
    private double chargeMah = 2500;
    private int bumps;
    private int wheelDrops;

    FakeCreateSensors(CreateModel model) {
        this.model = model;
        this.lastLeftTravelMm = model.leftTravelMm();
        this.lastRightTravelMm = model.rightTravelMm();
    }

    /** Counts what the wheels did in the model's last step of {@code dtS} and what it drew from the battery. */
    void stepped(double dtS) {
        double left = model.leftTravelMm() - lastLeftTravelMm;
        double right = model.rightTravelMm() - lastRightTravelMm;
        lastLeftTravelMm = model.leftTravelMm();
        lastRightTravelMm = model.rightTravelMm();
        unreportedDistanceMm += (left + right) / 2;
        unreportedAngleDeg += Math.toDegrees((right - left) / model.settings().axleMm());
        double currentMa = 250 + 0.8 * (Math.abs(model.leftWheelMmPerS()) + Math.abs(model.rightWheelMmPerS()));
        chargeMah = Math.max(0, chargeMah - currentMa * dtS / 3600);
    }

    /** Presses or releases the bumpers (packet 7). */
    void setBumps(boolean left, boolean right) {
        bumps = (left ? 0x02 : 0) | (right ? 0x01 : 0);
    }

    /** A wheel leaves the floor (packet 7). */
    void dropWheel() {
        wheelDrops = 0x04;
    }

    /** The wheels are back on the floor: safe mode was entered again. */
    void clearWheelDrops() {
        wheelDrops = 0;
    }

    /** The value of {@code packet} now, 0 for a packet the body does not sense; reading distance or angle resets it. */
    int value(SensorPacket packet) {
        switch (packet) {
            case BUMPS_WHEEL_DROPS:
                return bumps | wheelDrops;
            case DISTANCE: {
                int whole = (int) Math.round(unreportedDistanceMm);
                unreportedDistanceMm -= whole;
                return whole;
            }
            case ANGLE: {
                int whole = (int) Math.round(unreportedAngleDeg);
                unreportedAngleDeg -= whole;
                return whole;
            }
            case VOLTAGE:
                return (int) Math.round(14_000 + 2_400 * chargeMah / FakeCreate.CAPACITY_MAH);
            case CURRENT:
                return (int) -Math.round(250 + 0.8 * (Math.abs(model.leftWheelMmPerS())
                        + Math.abs(model.rightWheelMmPerS())));
            case TEMPERATURE:
                return 25;
            case BATTERY_CHARGE:
                return (int) Math.round(chargeMah);
            case BATTERY_CAPACITY:
                return FakeCreate.CAPACITY_MAH;
            case LEFT_ENCODER_COUNTS:
                return (short) Math.round(model.leftTravelMm() / FakeCreate.MM_PER_ENCODER_COUNT);
            case RIGHT_ENCODER_COUNTS:
                return (short) Math.round(model.rightTravelMm() / FakeCreate.MM_PER_ENCODER_COUNT);
            default:
                return 0;
        }
    }
}
