package org.starl.platforms.ardrone2;

import org.starl.platforms.ardrone2.control.DroneControl;
import org.starl.platforms.ardrone2.control.DroneLimits;
import org.starl.platforms.ardrone2.control.FlightState;
import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.ArrayList;
import java.util.List;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import org.junit.jupiter.api.Test;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.platform.Actuators;

/** The tracker against a recording DroneControl: what it commands, when, and within which limits. */
class DroneTrackerTest {

    /** Records every command; the flight state is set by the test. */
    static final class Recorder implements DroneControl {
        final List<String> commands = new ArrayList<>();
        FlightState state = FlightState.LANDED;
        double pitch;
        double roll;
        double gaz;
        double yawRate;

        @Override
        public void takeOff() {
            commands.add("takeOff in " + state);
        }

        @Override
        public void land() {
            commands.add("land");
        }

        @Override
        public void hover() {
            commands.add("hover");
        }

        @Override
        public void setYawSpeed(double yawRateRadPerS) {
            commands.add("yaw in " + state);
            yawRate = yawRateRadPerS;
        }

        @Override
        public void setPitch(double pitchRad) {
            commands.add("pitch in " + state);
            pitch = pitchRad;
        }

        @Override
        public void setRoll(double rollRad) {
            commands.add("roll in " + state);
            roll = rollRad;
        }

        @Override
        public void setGaz(double verticalSpeedMmPerS) {
            commands.add("gaz in " + state);
            gaz = verticalSpeedMmPerS;
        }

        @Override
        public FlightState flightState() {
            return state;
        }

        @Override
        public DroneLimits limits() {
            return DroneLimits.INDOOR;
        }
    }

    static final ItemPosition FAR = new ItemPosition(4000, 1000, 1000);

    @Test
    void takesOffByItselfWhenLandedAndCommandsNothingUntilInTheAir() {
        Recorder drone = new Recorder();
        DroneTracker tracker = new DroneTracker(TrackerGains.DEFAULT, drone);
        tracker.step(Pose.of(1000, 1000, 0, 0), FAR, 0.03);
        assertThat(drone.commands).containsExactly("takeOff in LANDED");
        drone.state = FlightState.TAKING_OFF;
        for (int i = 0; i < 50; i++) {
            tracker.step(Pose.of(1000, 1000, 10 * i, 0), FAR, 0.03);
        }
        drone.state = FlightState.LANDING;
        tracker.step(Pose.of(1000, 1000, 500, 0), FAR, 0.03);
        drone.state = FlightState.EMERGENCY;
        tracker.step(Pose.of(1000, 1000, 0, 0), FAR, 0.03);
        assertThat(drone.commands).containsExactly("takeOff in LANDED");
        drone.state = FlightState.HOVERING;
        tracker.step(Pose.of(1000, 1000, 1000, 0), FAR, 0.03);
        assertThat(drone.commands).containsExactlyInAnyOrder("takeOff in LANDED", "pitch in HOVERING",
                "roll in HOVERING", "gaz in HOVERING", "yaw in HOVERING");
    }

    @Test
    void fliesTowardsTheWayPointInItsOwnFrame() {
        Recorder drone = new Recorder();
        drone.state = FlightState.HOVERING;
        // Facing +y, the way-point straight ahead (+y) and above: nose down, no roll, climb.
        new DroneTracker(TrackerGains.DEFAULT, drone).step(Pose.of(1000, 1000, 1000, Math.PI / 2),
                new ItemPosition(1000, 3000, 1500), 0.03);
        assertThat(drone.pitch).isNegative();
        assertThat(Math.abs(drone.roll)).isLessThan(1e-9);
        assertThat(drone.gaz).isPositive();
        assertThat(Math.abs(drone.yawRate)).isLessThan(1e-9);
        // Facing +y, the way-point to the drone's right (+x): roll right, and turn clockwise to face it.
        Recorder right = new Recorder();
        right.state = FlightState.HOVERING;
        new DroneTracker(TrackerGains.DEFAULT, right).step(Pose.of(1000, 1000, 1000, Math.PI / 2),
                new ItemPosition(3000, 1000, 1000), 0.03);
        assertThat(right.roll).isPositive();
        assertThat(Math.abs(right.pitch)).isLessThan(1e-9);
        assertThat(right.yawRate).isNegative();
        assertThat(Math.abs(right.gaz)).isLessThan(1e-9);
    }

    @Property(tries = 300)
    void everyCommandIsWithinTheLimits(@ForAll @DoubleRange(min = -50_000, max = 50_000) double dx,
                                       @ForAll @DoubleRange(min = -50_000, max = 50_000) double dy,
                                       @ForAll @DoubleRange(min = -50_000, max = 50_000) double dz,
                                       @ForAll @DoubleRange(min = -3.2, max = 3.2) double yaw,
                                       @ForAll @DoubleRange(min = -500, max = 500) double jump) {
        Recorder drone = new Recorder();
        drone.state = FlightState.FLYING;
        DroneTracker tracker = new DroneTracker(TrackerGains.DEFAULT, drone);
        ItemPosition waypoint = new ItemPosition(2000 + dx, 1000 + dy, 1000 + dz);
        DroneLimits limits = DroneLimits.INDOOR;
        for (int i = 0; i < 20; i++) {
            // Fixes jumping about (noise, a lost fix) must not drive a command out of range either.
            tracker.step(Pose.of(2000 + (i % 3) * jump, 1000 - (i % 2) * jump, 1000, yaw), waypoint, 0.03);
            assertThat(Math.abs(drone.pitch)).isLessThanOrEqualTo(limits.maxTiltRad());
            assertThat(Math.abs(drone.roll)).isLessThanOrEqualTo(limits.maxTiltRad());
            assertThat(Math.abs(drone.gaz)).isLessThanOrEqualTo(limits.maxVerticalSpeedMmPerS());
            assertThat(Math.abs(drone.yawRate)).isLessThanOrEqualTo(limits.maxYawRateRadPerS());
        }
    }

    @Test
    void holdHovers() {
        Recorder drone = new Recorder();
        drone.state = FlightState.FLYING;
        DroneTracker tracker = new DroneTracker(TrackerGains.DEFAULT, drone);
        tracker.step(Pose.of(0, 0, 1000, 0), FAR, 0.03);
        tracker.hold();
        assertThat(drone.commands).endsWith("hover");
    }

    @Test
    void thePlatformsTrackerDrivesOnlyDroneControls() {
        ArDrone2 platform = new ArDrone2();
        Actuators other = () -> { };
        assertThatThrownBy(() -> platform.newTracker(platform.defaults(), other))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("DroneControl");
        assertThat(platform.newTracker(platform.defaults(), new Recorder())).isInstanceOf(DroneTracker.class);
    }

    /** Following a velocity: the drone flies at it in the plane and holds the way-point's height. */
    @Test
    void followingAVelocityFliesAtItAndHoldsTheHeight() {
        DroneModel model = new DroneModel(Airframe.AR_DRONE_2_INDOOR_HULL, DroneLimits.INDOOR, Pose.of(0, 0, 1000, 0));
        DroneTracker tracker = new DroneTracker(TrackerGains.DEFAULT, model);
        org.starl.runtime.random.RandomSource random = org.starl.runtime.random.RandomSource.seeded(1);
        ItemPosition before = null;
        for (int step = 0; step < 200; step++) {
            if (step == 150) {
                before = model.pose().position();
            }
            tracker.followVelocity(model.pose(), 300, -200, new ItemPosition(0, 0, 1200), 0.03);
            for (int i = 0; i < 3; i++) {
                model.step(0.01, org.starl.runtime.platform.Disturbance.NONE, random);
            }
        }
        ItemPosition after = model.pose().position();
        // Over the last 1.5 s.
        assertThat((after.x() - before.x()) / 1.5).isCloseTo(300, org.assertj.core.data.Offset.offset(30.0));
        assertThat((after.y() - before.y()) / 1.5).isCloseTo(-200, org.assertj.core.data.Offset.offset(30.0));
        assertThat(after.z()).isCloseTo(1200, org.assertj.core.data.Offset.offset(30.0));
    }
}
