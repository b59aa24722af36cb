package org.starl.platforms.fakes.create;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.io.PipedInputStream;
import java.io.PipedOutputStream;
import java.io.UncheckedIOException;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.starl.platforms.irobotcreate.CreateModel;
import org.starl.platforms.irobotcreate.IRobotCreate;
import org.starl.platforms.irobotcreate.driver.CreateDriver;
import org.starl.platforms.irobotcreate.driver.OiMode;
import org.starl.platforms.irobotcreate.driver.SensorFrame;
import org.starl.platforms.irobotcreate.driver.SensorPacket;
import org.starl.runtime.geom.Angles;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.ManualClock;
import org.starl.runtime.util.Lists;

/**
 * The driver against the fake Create over piped streams, all on one manual clock: the fake's
 * 15 ms cycle, both ends pumped every 5 ms, the tracker every control period. Deterministic.
 */
class PipedDriverTest {
    static final List<SensorPacket> STREAMED = Lists.of(SensorPacket.BUMPS_WHEEL_DROPS, SensorPacket.DISTANCE,
            SensorPacket.ANGLE, SensorPacket.VOLTAGE, SensorPacket.BATTERY_CHARGE, SensorPacket.BATTERY_CAPACITY,
            SensorPacket.OI_MODE, SensorPacket.LEFT_ENCODER_COUNTS, SensorPacket.RIGHT_ENCODER_COUNTS);
    /** How closely odometry from the distance and angle packets follows the true pose after a 1 m square. */
    static final double ODOMETRY_TOLERANCE_MM = 15;
    static final double ODOMETRY_TOLERANCE_RAD = Math.toRadians(2);

    private final ManualClock clock = new ManualClock();
    private CreateModel truth;
    private FakeCreate fake;
    private CreateDriver driver;

    @BeforeEach
    void connect() throws IOException {
        connect(CreateModel.Settings.CREATE_2);
    }

    private void connect(CreateModel.Settings settings) throws IOException {
        PipedOutputStream driverOut = new PipedOutputStream();
        PipedInputStream fakeIn = new PipedInputStream(driverOut, 1 << 16);
        PipedOutputStream fakeOut = new PipedOutputStream();
        PipedInputStream driverIn = new PipedInputStream(fakeOut, 1 << 16);
        truth = new CreateModel(settings, Pose.of(0, 0, 0, 0));
        fake = new FakeCreate(clock, truth, RandomSource.seeded(3), fakeIn, fakeOut);
        driver = new CreateDriver(driverIn, driverOut, truth.kinematics());
        fake.start();
        clock.schedulePeriodic(0, 5_000, () -> {
            try {
                fake.pumpInput();
                driver.sensors().pump();
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        });
    }

    private void runFor(double seconds) {
        clock.advanceBy((long) (seconds * 1e6));
    }

    @Test
    void theOiModeFollowsStartSafeFullAndDriveWorksOnlyInSafeOrFull() {
        assertThat(fake.mode()).isEqualTo(OiMode.OFF);
        driver.motion().straight(200);
        runFor(0.5);
        assertThat(truth.pose().position().x()).as("off: ignored").isZero();
        driver.motion().start();
        driver.motion().straight(200);
        runFor(0.5);
        assertThat(fake.mode()).isEqualTo(OiMode.PASSIVE);
        assertThat(truth.pose().position().x()).as("passive: ignored").isZero();
        CompletableFuture<SensorFrame> mode = driver.sensors().query(Lists.of(SensorPacket.OI_MODE));
        runFor(0.05);
        assertThat(mode.getNow(null).oiMode()).isEqualTo(OiMode.PASSIVE);
        driver.motion().safe();
        driver.motion().straight(200);
        runFor(1);
        assertThat(fake.mode()).isEqualTo(OiMode.SAFE);
        assertThat(truth.pose().position().x()).as("safe: drives").isBetween(150.0, 200.0);
        driver.motion().full();
        runFor(0.05);
        assertThat(fake.mode()).isEqualTo(OiMode.FULL);
        driver.motion().stop();
        runFor(0.1);
        assertThat(truth.speedMmPerS()).isZero();
        assertThat(fake.commandsIgnored()).as("the drives when off and passive").isEqualTo(2);
    }

    @Test
    void commandsTheFakeDoesNotModelAreSkippedByTheirLength() {
        driver.motion().startSafe();
        // LEDs (3 arguments), a song of two notes whose bytes include 137 (Drive) and 128 (Start),
        // play song, a byte that is no opcode; then a real Drive.
        driver.motion().send(new byte[] {(byte) 139, 2, 0, (byte) 128});
        driver.motion().send(new byte[] {(byte) 140, 0, 2, (byte) 137, 32, (byte) 128, 32});
        driver.motion().send(new byte[] {(byte) 141, 0, (byte) 250});
        driver.motion().straight(200);
        runFor(0.5);
        assertThat(truth.speedMmPerS()).isEqualTo(200);
        assertThat(fake.mode()).isEqualTo(OiMode.SAFE);
        assertThat(fake.bytesSkipped()).isEqualTo(1);
        assertThat(fake.commandsIgnored()).isEqualTo(3);
    }

    @Test
    void aWheelDropInSafeModeStopsTheRobotAndFallsBackToPassive() {
        driver.motion().startSafe();
        driver.sensors().stream(STREAMED);
        driver.motion().straight(300);
        runFor(0.5);
        assertThat(truth.speedMmPerS()).isPositive();
        fake.dropWheel();
        runFor(0.1);
        assertThat(truth.speedMmPerS()).isZero();
        assertThat(driver.sensors().latest().oiMode()).isEqualTo(OiMode.PASSIVE);
        assertThat(driver.sensors().latest().value(SensorPacket.BUMPS_WHEEL_DROPS) & 0x04).isNotZero();
    }

    @Test
    void queriesAreAnsweredWithTheSensorsValues() {
        driver.motion().startSafe();
        CompletableFuture<SensorFrame> one = driver.sensors().query(Lists.of(SensorPacket.VOLTAGE));
        CompletableFuture<SensorFrame> many = driver.sensors().query(Lists.of(SensorPacket.BATTERY_CHARGE,
                SensorPacket.BATTERY_CAPACITY, SensorPacket.OI_MODE, SensorPacket.TEMPERATURE));
        runFor(0.02);
        assertThat(one.getNow(null).voltageMv()).isBetween(14_000, 16_400);
        SensorFrame reply = many.getNow(null);
        assertThat(reply.packets()).containsExactly(SensorPacket.BATTERY_CHARGE, SensorPacket.BATTERY_CAPACITY,
                SensorPacket.OI_MODE, SensorPacket.TEMPERATURE);
        assertThat(reply.chargeMah()).isBetween(2400, 2500);
        assertThat(reply.capacityMah()).isEqualTo(FakeCreate.CAPACITY_MAH);
        assertThat(reply.oiMode()).isEqualTo(OiMode.SAFE);
        assertThat(reply.value(SensorPacket.TEMPERATURE)).isEqualTo(25);
        // Distance and angle in a reply count towards the odometry too.
        driver.motion().straight(250);
        runFor(1);
        driver.motion().stop();
        runFor(0.1);
        CompletableFuture<SensorFrame> moved = driver.sensors().query(Lists.of(SensorPacket.DISTANCE, SensorPacket.ANGLE));
        runFor(0.02);
        assertThat(moved.getNow(null).distanceMm()).isEqualTo((int) Math.round(truth.pose().position().x()));
        assertThat(driver.sensors().odometry().position().x()).isCloseTo(truth.pose().position().x(),
                org.assertj.core.api.Assertions.within(0.5));
    }

    @Test
    void aQueryWhileAStreamRunsIsRefused() {
        driver.motion().startSafe();
        driver.sensors().stream(STREAMED);
        assertThatThrownBy(() -> driver.sensors().query(Lists.of(SensorPacket.VOLTAGE))).isInstanceOf(IllegalStateException.class);
        driver.sensors().pauseStream();
        runFor(0.1);
        CompletableFuture<SensorFrame> voltage = driver.sensors().query(Lists.of(SensorPacket.VOLTAGE));
        runFor(0.02);
        assertThat(voltage.getNow(null).voltageMv()).isPositive();
    }

    @Test
    void framesArriveEvery15MsWithEveryPacketAskedFor() {
        driver.motion().startSafe();
        driver.sensors().stream(STREAMED);
        fake.setBumps(true, false);
        runFor(1.5);
        assertThat(fake.framesSent()).isBetween(99L, 101L);
        assertThat(driver.sensors().decoderStats().frames()).isEqualTo(fake.framesSent());
        assertThat(driver.sensors().decoderStats().badChecksums()).isZero();
        SensorFrame latest = driver.sensors().latest();
        assertThat(latest.packets()).isEqualTo(STREAMED);
        assertThat(latest.bumpLeft()).isTrue();
        assertThat(latest.bumpRight()).isFalse();
        assertThat(latest.oiMode()).isEqualTo(OiMode.SAFE);
        assertThat(latest.capacityMah()).isEqualTo(FakeCreate.CAPACITY_MAH);
        assertThat(latest.voltageMv()).isBetween(14_000, 16_400);
        driver.sensors().pauseStream();
        runFor(0.1);
        long paused = fake.framesSent();
        runFor(0.5);
        assertThat(fake.framesSent()).isEqualTo(paused);
        driver.sensors().resumeStream();
        runFor(0.15);
        assertThat(fake.framesSent()).isGreaterThan(paused + 8);
    }

    @Test
    void drivingASquareTheOdometryFollowsTheModel() {
        drivesASquare();
    }

    @Test
    void drivingASquareWithWheelNoiseTheOdometryStillFollowsTheModel() throws IOException {
        connect(CreateModel.Settings.CREATE_2.withNoise(0.05));
        drivesASquare();
    }

    private void drivesASquare() {
        driver.motion().startSafe();
        driver.sensors().stream(STREAMED);
        SquareDrive square = new SquareDrive(driver, truth::pose, 1000);
        clock.schedulePeriodic(0, IRobotCreate.PARAMETERS.controlPeriodMicros(), square::tick);
        for (int i = 0; i < 600 && !square.done(); i++) {
            runFor(0.05);
        }
        assertThat(square.done()).as("the square is driven within 30 s").isTrue();
        runFor(0.5);
        assertOdometryFollowsTheModel(square, driver, truth.pose());
        // The encoders count the wheels' travel: their mean is the distance driven.
        double leftMm = truth.leftTravelMm();
        int counts = driver.sensors().latest().leftEncoderCounts();
        assertThat(counts).isEqualTo((short) Math.round(leftMm / FakeCreate.MM_PER_ENCODER_COUNT));
    }

    static void assertOdometryFollowsTheModel(SquareDrive square, CreateDriver driver, Pose truthAtEnd) {
        assertThat(square.corners).hasSize(4);
        for (SquareDrive.Corner corner : square.corners) {
            assertThat(corner.odometry().position().planarDistance(corner.truth().position()))
                    .as("odometry at %s", corner.corner()).isLessThanOrEqualTo(ODOMETRY_TOLERANCE_MM);
            assertThat(Math.abs(Angles.wrapRad(corner.odometry().yawRad() - corner.truth().yawRad())))
                    .as("heading at %s", corner.corner()).isLessThanOrEqualTo(ODOMETRY_TOLERANCE_RAD);
        }
        Pose odometry = driver.sensors().odometry();
        assertThat(odometry.position().planarDistance(truthAtEnd.position())).isLessThanOrEqualTo(ODOMETRY_TOLERANCE_MM);
        assertThat(truthAtEnd.position().planarDistance(Pose.of(0, 0, 0, 0).position()))
                .as("back at the start").isLessThanOrEqualTo(IRobotCreate.PARAMETERS.qdMm());
        assertThat(Math.abs(Angles.wrapRad(truthAtEnd.yawRad() + Math.PI / 2)))
                .as("facing -y, down the last side").isLessThan(Math.toRadians(30));
        System.out.printf("square: odometry %s vs truth %s%n", odometry, truthAtEnd);
    }
}
