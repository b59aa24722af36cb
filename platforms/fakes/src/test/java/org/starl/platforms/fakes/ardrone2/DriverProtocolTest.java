package org.starl.platforms.fakes.ardrone2;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.starl.platforms.ardrone2.Airframe;
import org.starl.platforms.ardrone2.control.DroneLimits;
import org.starl.platforms.ardrone2.DroneModel;
import org.starl.platforms.ardrone2.control.FlightState;
import org.starl.platforms.ardrone2.driver.ArDroneDriver;
import org.starl.platforms.ardrone2.driver.Navdata;
import org.starl.platforms.ardrone2.driver.NavdataDemo;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.ManualClock;

/** The driver against the fake drone, joined in memory on one manual clock: the protocol step by step. */
class DriverProtocolTest {
    private final ManualClock clock = new ManualClock();
    private final MemoryLink atLink = new MemoryLink();
    private final MemoryLink navLink = new MemoryLink();
    private final DroneModel model = new DroneModel(Airframe.AR_DRONE_2_INDOOR_HULL, DroneLimits.INDOOR,
            Pose.of(1000, 1000, 0, 0));
    private final FakeArDrone fake = new FakeArDrone(clock, atLink.second(), navLink.second(), model,
            RandomSource.seeded(1));
    private final ArDroneDriver driver = new ArDroneDriver(clock, atLink.first(), navLink.first(), DroneLimits.INDOOR);

    private void startBoth() {
        fake.start();
        driver.start();
    }

    private void run(double seconds) {
        clock.advanceBy((long) (seconds * 1e6));
    }

    @Test
    void wakesNavdataThenConfiguresDemoModeAndTheLimitsEachWithItsAcknowledgement() {
        List<String> sent = new ArrayList<>();
        atLink.tamperTowardsSecond(datagram -> {
            sent.add(new String(datagram, java.nio.charset.StandardCharsets.US_ASCII));
            return datagram;
        });
        startBoth();
        run(0.2);
        assertThat(driver.latestNavdata()).as("bootstrap navdata arrived").isNotNull();
        run(2);
        assertThat(driver.configured()).isTrue();
        assertThat(fake.demoMode()).isTrue();
        assertThat(fake.configuration()).containsEntry("general:navdata_demo", "TRUE")
                .containsEntry("control:euler_angle_max", "0.209440")
                .containsEntry("control:control_vz_max", "700.000000")
                .containsEntry("control:control_yaw", "1.745329");
        Navdata latest = driver.latestNavdata();
        assertThat(latest.demo()).isNotNull();
        assertThat(latest.has(Navdata.DEMO_MODE_BIT)).isTrue();
        assertThat(latest.has(Navdata.BOOTSTRAP_BIT)).isFalse();
        assertThat(latest.has(Navdata.COMMAND_ACK_BIT)).as("the last acknowledgement was cleared").isFalse();
        // Each CONFIG is followed by CTRL=5,0 before the next CONFIG goes out.
        String all = String.join("", sent).replaceAll("AT\\*(REF|PCMD)=[^\r]*\r", "");
        assertThat(all).matches("(AT\\*CONFIG=\\d+,\"[^\"]+\",\"[^\"]+\"\r(AT\\*CTRL=\\d+,5,0\r)+){4}");
    }

    @Test
    void sendsADatagramEveryThirtyMillisecondsWithIncreasingSequenceNumbers() {
        List<Long> sequences = new ArrayList<>();
        AtParser parser = new AtParser();
        atLink.tamperTowardsSecond(datagram -> {
            for (AtParser.Parsed command : parser.parse(datagram, datagram.length)) {
                sequences.add(command.sequence());
            }
            return datagram;
        });
        startBoth();
        run(3);
        assertThat(driver.datagramsSent()).isBetween(99L, 102L);
        assertThat(driver.longestGapMicros()).isEqualTo(ArDroneDriver.SEND_PERIOD_MICROS)
                .isLessThan(ArDroneDriver.WATCHDOG_MICROS);
        assertThat(sequences.get(0)).isEqualTo(1);
        for (int i = 1; i < sequences.size(); i++) {
            assertThat(sequences.get(i)).isEqualTo(sequences.get(i - 1) + 1);
        }
        assertThat(parser.malformedCount()).isZero();
        assertThat(fake.staleCommands()).isZero();
    }

    @Test
    void takesOffAfterAFlatTrimFliesWithPcmdAndLandsWithTheStateReadBackFromNavdata() {
        startBoth();
        run(2);
        assertThat(driver.flightState()).isEqualTo(FlightState.LANDED);
        driver.takeOff();
        run(0.5);
        assertThat(fake.flatTrims()).isEqualTo(1);
        assertThat(driver.flightState()).isEqualTo(FlightState.TAKING_OFF);
        run(4);
        assertThat(driver.flightState()).isEqualTo(FlightState.HOVERING);
        assertThat(driver.latestNavdata().demo().altitudeMm()).isBetween(950, 1050);

        // Nose down flies forward (+x at yaw 0); a positive yaw speed turns counter-clockwise.
        driver.setPitch(Math.toRadians(-6));
        driver.setYawSpeed(Math.toRadians(30));
        run(1.5);
        assertThat(driver.flightState()).isEqualTo(FlightState.FLYING);
        assertThat(model.velocityXMmPerS()).isGreaterThan(300);
        assertThat(model.pose().yawRad()).isBetween(Math.toRadians(20), Math.toRadians(50));
        NavdataDemo demo = driver.latestNavdata().demo();
        assertThat(demo.pitchMilliDeg()).isLessThan(-5000);
        assertThat(demo.yawMilliDeg()).as("navdata yaw is clockwise").isLessThan(-15000);
        assertThat(demo.vxMmPerS()).isGreaterThan(300);

        driver.hover();
        run(3);
        assertThat(driver.flightState()).isEqualTo(FlightState.HOVERING);
        assertThat(model.speedMmPerS()).isLessThan(50);
        driver.land();
        run(4);
        assertThat(driver.flightState()).isEqualTo(FlightState.LANDED);
        assertThat(model.altitudeMm()).isZero();
        assertThat(driver.latestNavdata().has(Navdata.FLYING_BIT)).isFalse();
    }

    @Test
    void dropsNavdataOlderThanTheNewestAndSurvivesCorruptPackets() {
        // Towards the driver: every third packet is held back and delivered after the next; every fifth is corrupted.
        int[] count = {0};
        List<byte[]> late = new ArrayList<>();
        navLink.tamperTowardsFirst(packet -> {
            count[0]++;
            if (count[0] % 5 == 0) {
                packet[packet.length / 2] ^= 0x5A;
                return packet;
            }
            if (count[0] % 3 == 0) {
                late.add(packet);
                return null;
            }
            return packet;
        });
        startBoth();
        long[] lastSeen = {0};
        boolean[] monotonic = {true};
        clock.schedulePeriodic(0, 100_000, () -> {
            for (byte[] packet : late) {
                navLink.deliverToFirst(packet);
            }
            late.clear();
            Navdata latest = driver.latestNavdata();
            if (latest != null) {
                monotonic[0] &= latest.sequence() >= lastSeen[0];
                lastSeen[0] = latest.sequence();
            }
        });
        run(5);
        driver.takeOff();
        run(5);
        assertThat(monotonic[0]).isTrue();
        assertThat(driver.outOfOrderCount()).isPositive();
        assertThat(driver.codec().rejectedCount()).isPositive();
        assertThat(driver.configured()).isTrue();
        assertThat(driver.flightState()).isEqualTo(FlightState.HOVERING);
    }

    @Test
    void theFakeHoversWhenCommandsStopForTwoSecondsAndLandsLater() {
        startBoth();
        run(1);
        driver.takeOff();
        run(5);
        driver.setPitch(Math.toRadians(-5));
        run(0.5);
        assertThat(model.flightState()).isEqualTo(FlightState.FLYING);
        driver.close();
        run(1.9);
        assertThat(model.flightState()).isEqualTo(FlightState.FLYING);
        run(0.2);
        assertThat(model.flightState()).isEqualTo(FlightState.HOVERING);
        assertThat(fake.watchdogHovers()).isEqualTo(1);
        run(2.8);
        assertThat(model.flightState()).isEqualTo(FlightState.HOVERING);
        run(0.3);
        assertThat(model.flightState()).isEqualTo(FlightState.LANDING);
        run(3);
        assertThat(model.flightState()).isEqualTo(FlightState.LANDED);
        assertThat(fake.watchdogLandings()).isEqualTo(1);
    }

    @Test
    void theFakeIgnoresCommandsWhoseSequenceNumberIsNotNew() {
        List<byte[]> copies = new ArrayList<>();
        atLink.tamperTowardsSecond(datagram -> {
            copies.add(datagram.clone());
            return datagram;
        });
        startBoth();
        run(1);
        long accepted = fake.commandsAccepted();
        // Replay datagrams 2..10: every command in them is now old (each has a REF and a PCMD at least).
        for (byte[] old : copies.subList(1, 10)) {
            atLink.deliverToSecond(old);
        }
        run(0.02);
        assertThat(fake.staleCommands()).isGreaterThanOrEqualTo(18);
        assertThat(fake.commandsAccepted()).isGreaterThan(accepted);
    }
}
