package org.starl.platforms.irobotcreate;

import org.starl.platforms.irobotcreate.control.CreateKinematics;
import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.platform.Disturbance;
import org.starl.runtime.random.RandomSource;

/** The plant model: the unicycle of Table 2, exact arcs, the Create's limits, latency, noise, copies. */
class CreateModelTest {
    private static final RandomSource UNUSED = RandomSource.seeded(0);
    private static final CreateModel.Settings INSTANT = CreateModel.Settings.CREATE_1.withLatency(0);

    private static CreateModel at(double x, double y, double yaw, CreateModel.Settings settings) {
        return new CreateModel(settings, Pose.of(x, y, 0, yaw));
    }

    private static void run(CreateModel model, double seconds, double stepS) {
        int steps = (int) Math.round(seconds / stepS);
        for (int i = 0; i < steps; i++) {
            model.step(stepS, Disturbance.NONE, UNUSED);
        }
    }

    @Test
    void straightMovesAlongTheHeading() {
        CreateModel model = at(100, 200, Math.PI / 2, INSTANT);
        model.straight(200);
        run(model, 1, 0.01);
        assertThat(model.pose().position().x()).isCloseTo(100, within(1e-9));
        assertThat(model.pose().position().y()).isCloseTo(400, within(1e-9));
        assertThat(model.pose().yawRad()).isCloseTo(Math.PI / 2, within(1e-12));
    }

    @Test
    void thePoseReadInPlaceIsThePoseToTheBit() {
        CreateModel model = at(100, 200, 3.0, INSTANT);
        model.curve(300, 400);
        // Long enough that the heading wraps past pi.
        run(model, 7.3, 0.01);
        Pose pose = model.pose();
        assertThat(pose.yawRad()).isNotEqualTo(3.0);
        assertThat(new double[] {model.xMm(), model.yMm(), model.zMm(), model.yawRad()})
                .containsExactly(pose.position().x(), pose.position().y(), pose.position().z(), pose.yawRad());
    }

    @Test
    void turnRotatesInPlaceBothWays() {
        CreateModel model = at(0, 0, 0, INSTANT);
        model.turn(1.0);
        run(model, 1, 0.01);
        assertThat(model.pose().yawRad()).isCloseTo(1.0, within(1e-9));
        model.turn(-0.5);
        run(model, 1, 0.01);
        assertThat(model.pose().yawRad()).isCloseTo(0.5, within(1e-9));
        assertThat(model.pose().position().planarDistance(Pose.of(0, 0, 0, 0).position())).isLessThan(1e-9);
        assertThat(model.speedMmPerS()).as("turning in place is not rest").isEqualTo(0.5 * 129, within(1e-9));
    }

    @Test
    void curveFollowsItsCircle() {
        // Half a circle of radius 500 mm to the left at 200 mm/s.
        CreateModel model = at(0, 0, 0, INSTANT);
        model.curve(200, 500);
        run(model, Math.PI * 500 / 200, Math.PI * 500 / 200 / 100);
        assertThat(model.pose().position().x()).isCloseTo(0, within(1e-6));
        assertThat(model.pose().position().y()).isCloseTo(1000, within(1e-6));
        assertThat(Math.abs(model.pose().yawRad())).isCloseTo(Math.PI, within(1e-9));
    }

    @Test
    void commandsAreClampedToTheCreatesLimits() {
        CreateModel model = at(0, 0, 0, INSTANT);
        model.straight(900);
        model.step(0.01, Disturbance.NONE, UNUSED);
        assertThat(model.leftWheelMmPerS()).isEqualTo(500);
        model.turn(100);
        model.step(0.01, Disturbance.NONE, UNUSED);
        assertThat(model.rightWheelMmPerS()).isEqualTo(500);
        assertThat(model.leftWheelMmPerS()).isEqualTo(-500);
        model.curve(500, 200);
        model.step(0.01, Disturbance.NONE, UNUSED);
        assertThat(model.rightWheelMmPerS()).as("the outer wheel").isCloseTo(500, within(1e-9));
        assertThat(model.leftWheelMmPerS() / model.rightWheelMmPerS()).as("radius kept")
                .isCloseTo((200 - 129) / (200.0 + 129), within(1e-9));
        model.curve(100, 1e6);
        model.step(0.01, Disturbance.NONE, UNUSED);
        assertThat(model.kinematics().turnRateOf(new CreateKinematics.Wheels(model.leftWheelMmPerS(),
                model.rightWheelMmPerS()))).as("radius clamped to 2000 mm").isCloseTo(100 / 2000.0, within(1e-9));
        model.driveWheels(-700, 700);
        model.step(0.01, Disturbance.NONE, UNUSED);
        assertThat(model.leftWheelMmPerS()).isEqualTo(-500);
    }

    @Test
    void aCommandTakesEffectAfterTheLatency() {
        CreateModel model = at(0, 0, 0, CreateModel.Settings.CREATE_1.withLatency(0.02));
        model.straight(100);
        model.step(0.01, Disturbance.NONE, UNUSED);
        assertThat(model.pose().position().x()).isZero();
        model.step(0.01, Disturbance.NONE, UNUSED);
        assertThat(model.pose().position().x()).isCloseTo(0, within(1e-9));
        run(model, 0.98, 0.01);
        assertThat(model.pose().position().x()).isCloseTo(98, within(1e-9));
        // Mid-step: a 50 ms step sees 20 ms of the old command and 30 ms of the new one.
        model.stop();
        model.step(0.05, Disturbance.NONE, UNUSED);
        assertThat(model.pose().position().x()).isCloseTo(100, within(1e-9));
    }

    @Test
    void theResultDoesNotDependOnTheStepSize() {
        CreateModel fine = at(500, 500, 0.3, CreateModel.Settings.CREATE_1.withLatency(0.03));
        CreateModel coarse = fine.copy();
        RandomSource commands = RandomSource.seeded(9);
        for (int period = 0; period < 200; period++) {
            double v = commands.nextDouble(-500, 500);
            double r = commands.nextDouble(-2000, 2000);
            switch (commands.nextInt(3)) {
                case 0 -> {
                    fine.straight(v);
                    coarse.straight(v);
                }
                case 1 -> {
                    fine.turn(v / 100);
                    coarse.turn(v / 100);
                }
                default -> {
                    fine.curve(v, r);
                    coarse.curve(v, r);
                }
            }
            for (int i = 0; i < 5; i++) {
                fine.step(0.01, Disturbance.NONE, UNUSED);
            }
            coarse.step(0.05, Disturbance.NONE, UNUSED);
        }
        assertThat(fine.pose().position().planarDistance(coarse.pose().position())).isLessThan(1e-6);
        assertThat(fine.pose().yawRad()).isCloseTo(coarse.pose().yawRad(), within(1e-9));
    }

    @Test
    void aCopyIsIndependentAndKeepsCommandsOnTheirWay() {
        CreateModel model = at(0, 0, 0, CreateModel.Settings.CREATE_1.withLatency(0.02));
        model.straight(300);
        CreateModel copy = model.copy();
        run(model, 1, 0.01);
        run(copy, 1, 0.05);
        assertThat(copy.pose()).isEqualTo(model.pose());
        copy.turn(1);
        run(copy, 1, 0.01);
        run(model, 1, 0.01);
        assertThat(model.pose().yawRad()).isZero();
        assertThat(copy.pose().yawRad()).isNotZero();
    }

    @Test
    void manyCommandsOnTheirWayTakeEffectInOrderInACopyToo() {
        // A latency of ten control periods keeps ten commands on their way: more than a model
        // first has room for, and by the copy the oldest have long been taken off the front.
        CreateModel model = at(0, 0, 0, CreateModel.Settings.CREATE_1.withLatency(0.5));
        for (int period = 0; period < 40; period++) {
            if (period % 3 == 0) {
                model.turn(0.5);
            } else {
                model.curve(200 + 5 * period, 800);
            }
            model.step(0.05, Disturbance.NONE, UNUSED);
        }
        CreateModel copy = model.copy();
        for (int period = 0; period < 10; period++) {
            model.step(0.05, Disturbance.NONE, UNUSED);
        }
        run(copy, 0.5, 0.01);
        assertThat(copy.pose().position().planarDistance(model.pose().position())).isLessThan(1e-6);
        assertThat(copy.pose().yawRad()).isCloseTo(model.pose().yawRad(), within(1e-9));
        // The last command given (period 39's turn) is the one in effect once all have arrived, in both.
        double lastLeftMmPerS = model.kinematics().turn(0.5).leftMmPerS();
        assertThat(model.leftWheelMmPerS()).isEqualTo(lastLeftMmPerS);
        assertThat(copy.leftWheelMmPerS()).isEqualTo(lastLeftMmPerS);
    }

    @Test
    void haltStopsTheRobotWhereItIsAndDropsCommandsOnTheirWay() {
        CreateModel model = at(0, 0, 0, CreateModel.Settings.CREATE_1);
        model.straight(300);
        run(model, 0.5, 0.01);
        model.straight(400);
        model.haltAt(Pose.of(120, 5, 0, 0.1));
        run(model, 1, 0.01);
        assertThat(model.pose()).isEqualTo(Pose.of(120, 5, 0, 0.1));
        assertThat(model.speedMmPerS()).isZero();
    }

    @Test
    void noiseIsReproducibleFromTheSeedAndOnlyNoisyModelsDraw() {
        CreateModel.Settings noisy = CreateModel.Settings.CREATE_1.withNoise(0.1);
        CreateModel a = at(0, 0, 0, noisy);
        CreateModel b = at(0, 0, 0, noisy);
        CreateModel quiet = at(0, 0, 0, CreateModel.Settings.CREATE_1);
        RandomSource sa = RandomSource.seeded(5);
        RandomSource sb = RandomSource.seeded(5);
        RandomSource untouched = RandomSource.seeded(5);
        for (CreateModel model : new CreateModel[] {a, b, quiet}) {
            model.curve(300, 800);
        }
        for (int i = 0; i < 300; i++) {
            a.step(0.01, Disturbance.NONE, sa);
            b.step(0.01, Disturbance.NONE, sb);
            quiet.step(0.01, Disturbance.NONE, untouched);
        }
        assertThat(a.pose()).isEqualTo(b.pose());
        assertThat(a.pose().position().planarDistance(quiet.pose().position())).isGreaterThan(0.1);
        assertThat(untouched.nextLong()).as("a noise-free model draws nothing").isEqualTo(RandomSource.seeded(5).nextLong());
    }

    @Test
    void theWheelsTravelWhatThePoseShows() {
        CreateModel model = at(0, 0, 0, INSTANT);
        model.curve(250, -700);
        run(model, 2, 0.01);
        double travel = (model.leftTravelMm() + model.rightTravelMm()) / 2;
        double turned = (model.rightTravelMm() - model.leftTravelMm()) / model.settings().axleMm();
        assertThat(travel).isCloseTo(500, within(1e-9));
        assertThat(turned).isCloseTo(model.pose().yawRad(), within(1e-9));
    }
}
