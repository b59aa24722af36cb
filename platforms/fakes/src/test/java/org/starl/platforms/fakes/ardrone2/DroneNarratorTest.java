package org.starl.platforms.fakes.ardrone2;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.starl.platforms.ardrone2.Airframe;
import org.starl.platforms.ardrone2.control.DroneLimits;
import org.starl.platforms.ardrone2.DroneModel;
import org.starl.platforms.ardrone2.driver.ArDroneDriver;
import org.starl.platforms.fakes.Narration;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.ManualClock;

/**
 * What a person watching the fake drone reads while the driver wakes, configures and flies it,
 * then goes away (in memory, on one manual clock): each event once, flight commands once a period.
 */
class DroneNarratorTest {
    private final ManualClock clock = new ManualClock();
    private final MemoryLink atLink = new MemoryLink();
    private final MemoryLink navLink = new MemoryLink();
    private final FakeArDrone fake = new FakeArDrone(clock, atLink.second(), navLink.second(),
            new DroneModel(Airframe.AR_DRONE_2_INDOOR_HULL, DroneLimits.INDOOR, Pose.of(1000, 1000, 0, 0)),
            RandomSource.seeded(1));
    private final ArDroneDriver driver = new ArDroneDriver(clock, atLink.first(), navLink.first(), DroneLimits.INDOOR);
    private final List<String> lines = new ArrayList<>();

    private void run(double seconds) {
        clock.advanceBy((long) (seconds * 1e6));
    }

    private List<String> texts() {
        List<String> texts = new ArrayList<>();
        for (String line : lines) {
            texts.add(line.substring(line.indexOf(" s  ") + 4));
        }
        return texts;
    }

    @Test
    void tellsWakingConfigurationTakeOffFlightAndTheWatchdogLandingIt() {
        new DroneNarrator(fake, new Narration(clock, lines::add)).start(clock, 500_000);
        fake.start();
        run(3);
        assertThat(texts()).as("a drone nobody talks to says nothing but where it is")
                .containsExactly("pose x 1000 y 1000 z 0 mm, heading 0°");
        driver.start();
        run(3);
        assertThat(texts()).contains("a client woke the navdata: sending it navdata",
                "config general:navdata_demo = TRUE", "config control:euler_angle_max = 0.209440");
        assertThat(texts().stream().filter(line -> line.startsWith("hover"))).as("hovering on the ground is told once")
                .hasSize(1);
        driver.takeOff();
        run(6);
        assertThat(texts()).contains("flight landed -> taking off");
        int before = lines.size();
        driver.setPitch(-0.1);
        run(1.2);
        List<String> flying = texts().subList(before, lines.size());
        assertThat(flying).anyMatch(line -> line.matches("fly: roll \\+0\\.00, pitch -0\\.\\d\\d, climb \\+0\\.00, "
                + "yaw \\+0\\.00 of the limits \\(\\d+ commands\\)"));
        assertThat(flying.stream().filter(line -> line.startsWith("fly:")).count()).as("at most one a period")
                .isLessThanOrEqualTo(3);
        driver.close();
        run(10);
        assertThat(texts()).as("the client gone, the watchdog hovers, then lands").containsSubsequence(
                "no AT command for 2 s: hovering", "no AT command for 5 s: landing", "flight landing -> landed");
    }
}
