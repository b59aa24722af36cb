package org.starl.platforms.ardrone2;

import org.starl.platforms.ardrone2.control.DroneLimits;
import org.starl.platforms.ardrone2.control.FlightState;
import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import org.junit.jupiter.api.Test;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.platform.Disturbance;
import org.starl.runtime.random.RandomSource;

/** The plant model: ground, take-off, hover, Table 2's accelerations, limits, landing, wind, copies. */
class DroneModelTest {
    static final double DT = 0.01;
    static final RandomSource NO_NOISE = RandomSource.seeded(0);
    /** Take-off, from the command to hovering at about 1 m: the real drone needs a few seconds. */
    static final double TAKE_OFF_MIN_S = 2.5;
    static final double TAKE_OFF_MAX_S = 4.5;

    static DroneModel landed() {
        return new DroneModel(Airframe.AR_DRONE_2_INDOOR_HULL, DroneLimits.INDOOR, Pose.of(1000, 1000, 0, 0));
    }

    static DroneModel hovering(double yawRad) {
        return new DroneModel(Airframe.AR_DRONE_2_INDOOR_HULL, DroneLimits.INDOOR, Pose.of(1000, 1000, 1500, yawRad));
    }

    static void run(DroneModel model, double seconds, Disturbance wind) {
        for (int i = 0; i < Math.round(seconds / DT); i++) {
            model.step(DT, wind, NO_NOISE);
        }
    }

    @Test
    void aLandedDroneStaysOnTheGroundIgnoringFlightCommandsAndWind() {
        DroneModel model = landed();
        assertThat(model.flightState()).isEqualTo(FlightState.LANDED);
        model.setPitch(-0.2);
        model.setGaz(700);
        model.hover();
        model.land();
        run(model, 5, new Disturbance(3000, -2000, 0));
        assertThat(model.flightState()).isEqualTo(FlightState.LANDED);
        assertThat(model.pose()).isEqualTo(Pose.of(1000, 1000, 0, 0));
        assertThat(model.speedMmPerS()).isZero();
    }

    @Test
    void thePoseReadInPlaceIsThePoseToTheBit() {
        DroneModel model = landed();
        model.takeOff();
        run(model, 8, Disturbance.NONE);
        model.setPitch(-0.1);
        model.setYawSpeed(0.5);
        run(model, 2, new Disturbance(300, -200, 0));
        Pose pose = model.pose();
        assertThat(pose.position().z()).as("in the air").isGreaterThan(500);
        assertThat(new double[] {model.xMm(), model.yMm(), model.zMm(), model.yawRad()})
                .containsExactly(pose.position().x(), pose.position().y(), pose.position().z(), pose.yawRad());
    }

    @Test
    void takeOffSpinsUpThenClimbsToAboutOneMetreAndHovers() {
        DroneModel model = landed();
        model.takeOff();
        assertThat(model.flightState()).isEqualTo(FlightState.TAKING_OFF);
        run(model, Airframe.AR_DRONE_2_INDOOR_HULL.spinUpS() - 0.05, Disturbance.NONE);
        assertThat(model.altitudeMm()).as("still spinning up on the ground").isZero();
        // Flight commands are ignored while taking off.
        model.setPitch(-0.2);
        double t = Airframe.AR_DRONE_2_INDOOR_HULL.spinUpS() - 0.05;
        while (model.flightState() == FlightState.TAKING_OFF && t < 10) {
            model.step(DT, Disturbance.NONE, NO_NOISE);
            t += DT;
            assertThat(model.velocityZMmPerS()).isLessThanOrEqualTo(700 + 1e-6);
        }
        assertThat(model.flightState()).isEqualTo(FlightState.HOVERING);
        assertThat(t).isBetween(TAKE_OFF_MIN_S, TAKE_OFF_MAX_S);
        assertThat(model.altitudeMm()).isBetween(960.0, 1010.0);
        assertThat(model.pose().position().planarDistance(Pose.of(1000, 1000, 0, 0).position())).isLessThan(1e-9);
    }

    @Test
    void hoverIsAnEquilibrium() {
        DroneModel model = hovering(0.3);
        run(model, 10, Disturbance.NONE);
        assertThat(model.pose().position().distance(Pose.of(1000, 1000, 1500, 0).position())).isLessThan(1e-6);
        assertThat(model.pose().yawRad()).isCloseTo(0.3, within(1e-9));
        assertThat(model.speedMmPerS()).isLessThan(1e-6);
        assertThat(model.pitchRad()).isZero();
        assertThat(model.rollRad()).isZero();
    }

    @Test
    void aSteadyTiltAcceleratesAsTable2SaysInTheDronesFrame() {
        // Facing +y (yaw 90°): nose down flies +y; right side down flies +x (the drone's right).
        DroneModel model = hovering(Math.PI / 2);
        model.setPitch(Math.toRadians(-5));
        run(model, 1.5, Disturbance.NONE);
        assertThat(model.velocityYMmPerS()).isGreaterThan(500);
        assertThat(Math.abs(model.velocityXMmPerS())).isLessThan(1);
        assertThat(model.pitchRad()).isCloseTo(Math.toRadians(-5), within(1e-3));
        // Once the attitude has settled: a = g tan θ less drag, height held.
        double v = model.velocityYMmPerS();
        model.step(DT, Disturbance.NONE, NO_NOISE);
        double accel = (model.velocityYMmPerS() - v) / DT;
        double expected = DroneModel.G_MM_PER_S2 * Math.tan(Math.toRadians(5)) - 0.21 / 0.42 * model.velocityYMmPerS();
        assertThat(accel).isCloseTo(expected, within(5.0));
        assertThat(model.altitudeMm()).isCloseTo(1500, within(1.0));

        DroneModel rolling = hovering(Math.PI / 2);
        rolling.setRoll(Math.toRadians(5));
        run(rolling, 1.5, Disturbance.NONE);
        assertThat(rolling.velocityXMmPerS()).isGreaterThan(500);
        assertThat(Math.abs(rolling.velocityYMmPerS())).isLessThan(1);
    }

    @Property(tries = 200)
    void tiltVerticalSpeedAndYawRateStayWithinTheFirmwareLimits(
            @ForAll @DoubleRange(min = -3, max = 3) double pitch, @ForAll @DoubleRange(min = -3, max = 3) double roll,
            @ForAll @DoubleRange(min = -5000, max = 5000) double gaz, @ForAll @DoubleRange(min = -20, max = 20) double yaw,
            @ForAll @DoubleRange(min = -3.1, max = 3.1) double heading) {
        DroneModel model = hovering(heading);
        model.setPitch(pitch);
        model.setRoll(roll);
        model.setGaz(gaz);
        model.setYawSpeed(yaw);
        DroneLimits limits = DroneLimits.INDOOR;
        for (int i = 0; i < 300; i++) {
            model.step(DT, Disturbance.NONE, NO_NOISE);
            assertThat(Math.abs(model.pitchRad())).isLessThanOrEqualTo(limits.maxTiltRad() + 1e-12);
            assertThat(Math.abs(model.rollRad())).isLessThanOrEqualTo(limits.maxTiltRad() + 1e-12);
            assertThat(Math.abs(model.velocityZMmPerS())).isLessThanOrEqualTo(limits.maxVerticalSpeedMmPerS() + 1e-9);
            assertThat(Math.abs(model.yawRateRadPerS())).isLessThanOrEqualTo(limits.maxYawRateRadPerS() + 1e-12);
            assertThat(model.altitudeMm()).isGreaterThanOrEqualTo(0);
        }
    }

    @Test
    void theGroundStopsADescent() {
        DroneModel model = hovering(0);
        model.setGaz(-700);
        run(model, 5, Disturbance.NONE);
        assertThat(model.altitudeMm()).isZero();
        assertThat(model.velocityZMmPerS()).isGreaterThanOrEqualTo(0);
        assertThat(model.flightState()).as("flying into the floor is not landing").isEqualTo(FlightState.FLYING);
    }

    @Test
    void landingDescendsAndTouchesDown() {
        DroneModel model = hovering(0);
        model.land();
        assertThat(model.flightState()).isEqualTo(FlightState.LANDING);
        run(model, 2.5, Disturbance.NONE);
        assertThat(model.flightState()).isEqualTo(FlightState.LANDING);
        run(model, 1.5, Disturbance.NONE);
        assertThat(model.flightState()).isEqualTo(FlightState.LANDED);
        assertThat(model.altitudeMm()).isZero();
        assertThat(model.speedMmPerS()).isZero();
    }

    @Test
    void windDragsAHoveringDroneDownwindAtAFractionOfTheWindSpeed() {
        DroneModel model = hovering(0);
        run(model, 20, new Disturbance(1000, 0, 0));
        // The firmware's ground-speed hold leaves v = c w / (M k_h + c): 0.21 / (0.42 * 2 + 0.21) of the wind.
        assertThat(model.velocityXMmPerS()).isCloseTo(200, within(5.0));
        assertThat(Math.abs(model.velocityYMmPerS())).isLessThan(1);
        assertThat(model.pitchRad()).as("leaning into the wind").isPositive();
    }

    @Test
    void cuttingTheMotorsInFlightFalls() {
        DroneModel model = hovering(0);
        model.cutMotors();
        run(model, 1, Disturbance.NONE);
        assertThat(model.flightState()).isEqualTo(FlightState.EMERGENCY);
        assertThat(model.altitudeMm()).isZero();
        model.takeOff();
        assertThat(model.flightState()).isEqualTo(FlightState.EMERGENCY);
        model.resetEmergency();
        assertThat(model.flightState()).isEqualTo(FlightState.LANDED);
    }

    @Test
    void aCopyIsIndependentAndEvolvesTheSame() {
        DroneModel model = hovering(0);
        model.setPitch(-0.1);
        run(model, 0.5, Disturbance.NONE);
        DroneModel copy = model.copy();
        run(model, 1, Disturbance.NONE);
        run(copy, 1, Disturbance.NONE);
        assertThat(copy.pose()).isEqualTo(model.pose());
        copy.hover();
        run(copy, 1, Disturbance.NONE);
        run(model, 1, Disturbance.NONE);
        assertThat(model.flightState()).isEqualTo(FlightState.FLYING);
        assertThat(copy.flightState()).isEqualTo(FlightState.HOVERING);
        assertThat(copy.pose()).isNotEqualTo(model.pose());
    }

    @Test
    void haltAtStopsTheDroneWhereItIsButKeepsItsAttitude() {
        DroneModel model = hovering(0);
        model.setPitch(-0.2);
        run(model, 1, Disturbance.NONE);
        double pitch = model.pitchRad();
        Pose contact = Pose.of(1500, 1000, 1500, 0.1);
        model.haltAt(contact);
        assertThat(model.pose()).isEqualTo(contact);
        assertThat(model.speedMmPerS()).isZero();
        // The rotors still tilt it: the next steps accelerate it again, away from what it hit if it tilts so.
        assertThat(model.pitchRad()).isEqualTo(pitch).isNotZero();
        run(model, 0.2, Disturbance.NONE);
        assertThat(model.speedMmPerS()).isPositive();
    }

    @Test
    void oneLongStepIsSplitAndAgreesWithShortOnes() {
        DroneModel coarse = hovering(0.5);
        DroneModel fine = hovering(0.5);
        for (DroneModel m : new DroneModel[] {coarse, fine}) {
            m.setPitch(-0.15);
            m.setRoll(0.1);
            m.setYawSpeed(1.0);
            m.setGaz(300);
        }
        coarse.step(0.3, Disturbance.NONE, NO_NOISE);
        run(fine, 0.3, Disturbance.NONE);
        assertThat(coarse.pose().position().distance(fine.pose().position())).isLessThan(0.5);
    }

    @Test
    void processNoiseDrawsFromTheSourceOnlyWhenAsked() {
        RandomSource used = RandomSource.seeded(5);
        DroneModel quiet = landed();
        quiet.takeOff();
        for (int i = 0; i < 500; i++) {
            quiet.step(DT, Disturbance.NONE, used);
        }
        assertThat(used.nextLong()).as("a noise-free model draws nothing").isEqualTo(RandomSource.seeded(5).nextLong());

        DroneModel noisy = new DroneModel(Airframe.AR_DRONE_2_INDOOR_HULL.withAccelerationNoise(200), DroneLimits.INDOOR,
                Pose.of(1000, 1000, 1500, 0));
        DroneModel again = noisy.copy();
        RandomSource a = RandomSource.seeded(8);
        RandomSource b = RandomSource.seeded(8);
        for (int i = 0; i < 500; i++) {
            noisy.step(DT, Disturbance.NONE, a);
            again.step(DT, Disturbance.NONE, b);
        }
        assertThat(noisy.pose()).as("deterministic given the source").isEqualTo(again.pose());
        assertThat(noisy.pose().position().distance(Pose.of(1000, 1000, 1500, 0).position())).isPositive();
    }

    @Test
    void rk4ConvergesAtFourthOrder() {
        // y'' = -y from (1, 0): the error at t = 1 shrinks 16-fold when the step halves.
        double coarse = oscillatorError(0.1);
        double fine = oscillatorError(0.05);
        assertThat(coarse / fine).isBetween(14.0, 18.0);
    }

    private static double oscillatorError(double h) {
        Derivatives f = new Derivatives() {
            @Override
            public int dimension() {
                return 2;
            }

            @Override
            public void compute(double[] y, double[] yDot) {
                yDot[0] = y[1];
                yDot[1] = -y[0];
            }
        };
        Rk4Integrator rk4 = new Rk4Integrator(2);
        double[] y = {1, 0};
        for (int i = 0; i < Math.round(1 / h); i++) {
            rk4.step(f, y, h);
        }
        return Math.abs(y[0] - Math.cos(1));
    }
}
