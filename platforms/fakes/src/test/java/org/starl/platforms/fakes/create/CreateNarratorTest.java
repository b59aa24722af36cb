package org.starl.platforms.fakes.create;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.starl.platforms.fakes.Narration;
import org.starl.platforms.irobotcreate.CreateModel;
import org.starl.platforms.irobotcreate.driver.OpenInterface;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.ManualClock;

/** What a person watching the fake Create reads: mode changes at once, drive commands and the pose once a period. */
class CreateNarratorTest {
    private final ManualClock clock = new ManualClock();
    private final List<String> lines = new ArrayList<>();
    private FakeCreate fake;

    @BeforeEach
    void start() {
        fake = new FakeCreate(clock, new CreateModel(CreateModel.Settings.CREATE_1, Pose.of(500, 500, 0, 0)),
                RandomSource.seeded(1), new ByteArrayInputStream(new byte[0]), new ByteArrayOutputStream());
        fake.start();
        new CreateNarrator(fake, new Narration(clock, lines::add)).start(clock, 1_000_000);
    }

    private void send(byte[] command) {
        fake.accept(command, 0, command.length);
    }

    @Test
    void modesAtOnceDriveCommandsAndThePoseOnceAPeriod() {
        send(OpenInterface.driveDirect(200, 200));
        send(OpenInterface.start());
        send(OpenInterface.safe());
        assertThat(lines).containsExactly("     0.0 s  mode off -> passive", "     0.0 s  mode passive -> safe");
        for (int i = 0; i < 20; i++) {
            send(OpenInterface.driveDirect(200, 100));
            clock.advanceBy(45_000);
        }
        clock.advanceBy(100_000);
        assertThat(lines).hasSize(4);
        assertThat(lines.get(2)).isEqualTo("     1.0 s  drive: left 100 mm/s, right 200 mm/s (20 commands)");
        Matcher pose = Pattern.compile("     1\\.0 s  pose x (\\d+) y (\\d+) z 0 mm, heading (\\d+)°").matcher(lines.get(3));
        assertThat(pose.matches()).as(lines.get(3)).isTrue();
        assertThat(Integer.parseInt(pose.group(1))).as("x: it drove forward").isGreaterThan(600);
        assertThat(Integer.parseInt(pose.group(3))).as("heading: the right wheel was faster").isBetween(10, 40);
    }

    @Test
    void theSameSpeedsAreNotToldAgainNorARobotAtRest() {
        send(OpenInterface.start());
        send(OpenInterface.safe());
        send(OpenInterface.driveDirect(0, 0));
        clock.advanceBy(1_000_000);
        send(OpenInterface.driveDirect(0, 0));
        clock.advanceBy(2_000_000);
        assertThat(lines).containsExactly("     0.0 s  mode off -> passive", "     0.0 s  mode passive -> safe",
                "     1.0 s  pose x 500 y 500 z 0 mm, heading 0°");
    }

    @Test
    void driveCommandsOutsideSafeAndFullModeAreCountedAsIgnored() {
        send(OpenInterface.start());
        send(OpenInterface.driveDirect(100, 100));
        send(OpenInterface.driveDirect(100, 100));
        clock.advanceBy(1_000_000);
        assertThat(lines).contains("     1.0 s  2 drive commands ignored in passive mode (only safe and full mode "
                + "drive the wheels)");
        fake.dropWheel();
        send(OpenInterface.safe());
        fake.dropWheel();
        assertThat(lines).endsWith("     1.0 s  mode passive -> safe", "     1.0 s  mode safe -> passive");
    }
}
