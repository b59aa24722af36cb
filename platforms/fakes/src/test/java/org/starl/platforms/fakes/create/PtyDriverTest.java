package org.starl.platforms.fakes.create;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.FileInputStream;
import java.io.FileOutputStream;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.starl.platforms.irobotcreate.control.CreateKinematics;
import org.starl.platforms.irobotcreate.CreateModel;
import org.starl.platforms.irobotcreate.IRobotCreate;
import org.starl.platforms.irobotcreate.driver.CreateDriver;
import org.starl.platforms.irobotcreate.driver.OiMode;
import org.starl.platforms.irobotcreate.driver.SensorFrame;
import org.starl.platforms.irobotcreate.driver.SensorPacket;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.WallClock;
import org.starl.runtime.util.Lists;

/**
 * The driver against the fake Create over a real serial line, as far as a test can have one:
 * a pair of pseudo-terminals joined by {@code socat -d -d pty,raw,echo=0 pty,raw,echo=0}.
 * Both ends run in wall time on threads (the fake on a {@link WallClock}, the driver with its
 * reader thread, the tracker on another clock). Skipped, saying so, where socat is missing.
 */
class PtyDriverTest {
    private static final long SQUARE_TIMEOUT_S = 30;


    @Test
    @Timeout(value = 60, unit = TimeUnit.SECONDS)
    void drivesASquareOverAPseudoTerminalPair() throws Exception {
        assumeTrue(PtyPair.socatInstalled(), "socat is not installed, so the pseudo-terminal test is skipped "
                + "(CI's .ci/run installs it; locally: apt-get install socat)");
        PtyPair pty = PtyPair.open();
        List<Throwable> errors = Collections.synchronizedList(new ArrayList<>());
        WallClock fakeClock = new WallClock("fake-create", errors::add);
        WallClock robotClock = new WallClock("robot", errors::add);
        CreateDriver driver = null;
        FakeCreate fake = null;
        try {
            driver = new CreateDriver(new FileInputStream(pty.robotEnd), new FileOutputStream(pty.robotEnd),
                    new CreateKinematics(CreateKinematics.CREATE_2_AXLE_MM));
            CreateModel truth = new CreateModel(CreateModel.Settings.CREATE_2, Pose.of(0, 0, 0, 0));
            fake = new FakeCreate(fakeClock, truth, RandomSource.seeded(1), new FileInputStream(pty.fakeEnd),
                    new FileOutputStream(pty.fakeEnd));
            fake.startReader("fake-create-reader");
            fake.start();
            driver.sensors().startReader("driver-reader");

            driver.motion().startSafe();
            // Every byte value crosses the line unchanged: 19 (XOFF), 17 (XON), 13 (CR) included.
            CompletableFuture<SensorFrame> mode = driver.sensors().query(Lists.of(SensorPacket.OI_MODE, SensorPacket.VOLTAGE));
            assertThat(mode.get(5, TimeUnit.SECONDS).oiMode()).isEqualTo(OiMode.SAFE);

            driver.sensors().stream(PipedDriverTest.STREAMED);
            SquareDrive square = new SquareDrive(driver, fake::truePose, 600);
            robotClock.schedulePeriodic(0, IRobotCreate.PARAMETERS.controlPeriodMicros(), square::tick);
            assertThat(square.finished.await(SQUARE_TIMEOUT_S, TimeUnit.SECONDS))
                    .as("the square is driven within %d s", SQUARE_TIMEOUT_S).isTrue();
            robotClock.close();
            driver.motion().stop();
            long framesBefore = fake.framesSent();
            // Let the stop and a few more frames cross the line; then odometry and truth are both at rest.
            awaitFrames(driver, driver.sensors().decoderStats().frames() + 10);
            Pose truthAtEnd = fake.truePose();
            assertThat(driver.sensors().decoderStats().badChecksums()).as("no byte was mangled by the line").isZero();
            assertThat(driver.sensors().decoderStats().discardedBytes()).isZero();
            assertThat(fake.framesSent()).isGreaterThan(framesBefore);
            assertThat(fake.ioError()).isNull();
            assertThat(driver.sensors().readError()).isNull();
            assertThat(errors).isEmpty();
            PipedDriverTest.assertOdometryFollowsTheModel(square, driver, truthAtEnd);
        } finally {
            robotClock.close();
            if (driver != null) {
                driver.close();
            }
            if (fake != null) {
                fake.close();
            }
            fakeClock.close();
            pty.close();
        }
    }

    /** Waits (bounded) until the driver has decoded {@code count} frames. */
    private static void awaitFrames(CreateDriver driver, long count) throws InterruptedException {
        BlockingQueue<SensorFrame> frames = new LinkedBlockingQueue<>();
        driver.sensors().addListener(frames::add);
        while (driver.sensors().decoderStats().frames() < count) {
            assertThat(frames.poll(2, TimeUnit.SECONDS)).as("frames keep coming").isNotNull();
        }
    }
}
