package org.starl.platforms.irobotcreate;

import org.starl.platforms.irobotcreate.control.CreateActuators;
import org.starl.platforms.irobotcreate.control.CreateKinematics;
import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.platform.PlatformParameters;
import org.starl.runtime.random.RandomSource;

/**
 * The tracker in closed loop with the model (WPILib style: run plant and controller, assert
 * the end state within named tolerances). The model has the default 20 ms latency and 5 %
 * wheel-speed noise; position fixes come every sensor period at a random phase.
 */
class CreateTrackerTest {
    private static final PlatformParameters PARAMETERS = IRobotCreate.PARAMETERS;
    private static final CreateTracker.Gains GAINS = CreateTracker.Gains.DEFAULT;
    private static final CreateModel.Settings MODEL = CreateModel.Settings.CREATE_1.withNoise(0.05);

    /**
     * The time within which the robot is inside the q_d-ball of a way-point {@code distanceMm}
     * away: turning round (at most 180° at up to 2.5 rad/s, under 2 s with the slow start and
     * end of the turn) plus the distance at 300 mm/s (cruise is 400; curving and slowing near
     * the way-point cost the rest). Measured worst over these 200 runs: 2.0 s + 2.4 s/m.
     */
    static double reachBoundS(double distanceMm) {
        return 3.0 + distanceMm / 300;
    }

    @Test
    void fromRandomStartsTheRobotReachesTheQdBallInBoundedTimeAndStaysForTheDwellTime() {
        RandomSource random = RandomSource.seeded(2024);
        double worstEntryMarginS = Double.POSITIVE_INFINITY;
        double worstSettleS = 0;
        double worstFinalMm = 0;
        for (int run = 0; run < 200; run++) {
            double x = random.nextDouble(-2000, 2000);
            double y = random.nextDouble(-2000, 2000);
            double heading = random.nextDouble(-Math.PI, Math.PI);
            double bearing = random.nextDouble(-Math.PI, Math.PI);
            double distance = random.nextDouble(0, 4000);
            ItemPosition waypoint = ItemPosition.of(x + distance * Math.cos(bearing), y + distance * Math.sin(bearing));
            TrackerLoop loop = new TrackerLoop(new CreateModel(MODEL, Pose.of(x, y, 0, heading)), GAINS, PARAMETERS,
                    waypoint, random.split(), random.nextInt(50) * 1000L);
            double bound = reachBoundS(distance);
            loop.runFor(bound + PARAMETERS.dtS() + 2);

            String run_ = "run " + run + " from " + Pose.of(x, y, 0, heading) + " to " + waypoint;
            assertThat(loop.firstInsideMicros).as("%s: never inside q_d", run_).isNotNegative();
            double entryS = loop.firstInsideMicros / 1e6;
            assertThat(entryS).as("%s: inside q_d within %.2f s", run_, bound).isLessThanOrEqualTo(bound);
            assertThat(loop.leftAfterEntering).as("%s: left the q_d-ball after entering it", run_).isFalse();
            assertThat(loop.longestInsideMicros).as("%s: stayed for d_t", run_).isGreaterThanOrEqualTo(PARAMETERS.dtMicros());
            double settleS = (loop.lastMovingMicros - loop.firstInsideMicros) / 1e6;
            assertThat(settleS).as("%s: at rest within d_t of entering, so done means stopped", run_)
                    .isLessThanOrEqualTo(PARAMETERS.dtS());
            assertThat(loop.distanceMm()).as("%s: parked within arrivedWithinMm", run_)
                    .isLessThanOrEqualTo(GAINS.arrivedWithinMm());
            assertThat(loop.maxWheelSpeedMmPerS).as("%s: wheel speed limit", run_)
                    .isLessThanOrEqualTo(CreateKinematics.MAX_WHEEL_SPEED_MM_PER_S);
            worstEntryMarginS = Math.min(worstEntryMarginS, bound - entryS);
            worstSettleS = Math.max(worstSettleS, settleS);
            worstFinalMm = Math.max(worstFinalMm, loop.distanceMm());
        }
        System.out.printf("tracker, 200 runs: least margin to the reach bound %.2f s, worst settle %.2f s, "
                + "worst parking error %.1f mm%n", worstEntryMarginS, worstSettleS, worstFinalMm);
    }

    @Test
    void aParkedRobotStaysInsideQdDespiteNoisyFixes() {
        // Motion-capture fixes with 5 mm of noise per axis: the hysteresis keeps the robot still.
        RandomSource random = RandomSource.seeded(77);
        double worstFixMm = 0;
        for (int run = 0; run < 20; run++) {
            ItemPosition waypoint = ItemPosition.of(random.nextDouble(-1000, 1000), random.nextDouble(-1000, 1000));
            TrackerLoop loop = new TrackerLoop(new CreateModel(MODEL, Pose.of(0, 0, 0, random.nextDouble(-3, 3))),
                    GAINS, PARAMETERS, waypoint, random.split(), 0, 5);
            loop.runFor(15);
            assertThat(loop.distanceMm()).as("run %d parked", run).isLessThanOrEqualTo(GAINS.resumeBeyondMm());
            loop.restartRecord();
            loop.runFor(30);
            assertThat(loop.worstFixDistanceMm).as("run %d: every fix of the parked robot within q_d", run)
                    .isLessThanOrEqualTo(PARAMETERS.qdMm());
            assertThat(loop.distanceMm()).isLessThanOrEqualTo(GAINS.resumeBeyondMm());
            worstFixMm = Math.max(worstFixMm, loop.worstFixDistanceMm);
        }
        System.out.printf("parked with 5 mm fix noise, 20 x 30 s: farthest fix %.1f mm%n", worstFixMm);
    }

    @Test
    void holdStopsTheRobot() {
        CreateModel model = new CreateModel(CreateModel.Settings.CREATE_1, Pose.of(0, 0, 0, 0));
        CreateTracker tracker = new CreateTracker(GAINS, model.kinematics(), model, IRobotCreate.AVOIDANCE.referenceAheadMm());
        tracker.step(model.pose(), ItemPosition.of(3000, 0), 0.05);
        for (int i = 0; i < 100; i++) {
            model.step(0.01, org.starl.runtime.platform.Disturbance.NONE, RandomSource.seeded(0));
        }
        assertThat(model.speedMmPerS()).isPositive();
        tracker.hold();
        for (int i = 0; i < 10; i++) {
            model.step(0.01, org.starl.runtime.platform.Disturbance.NONE, RandomSource.seeded(0));
        }
        assertThat(model.speedMmPerS()).isZero();
    }

    @Test
    void aWayPointBehindTurnsInPlaceFirst() {
        RecordingActuators commands = new RecordingActuators();
        CreateTracker tracker = new CreateTracker(GAINS, new CreateKinematics(258), commands, IRobotCreate.AVOIDANCE.referenceAheadMm());
        tracker.step(Pose.of(0, 0, 0, 0), ItemPosition.of(-1000, 10), 0.05);
        assertThat(commands.last).isEqualTo("turn 2.5");
        tracker.step(Pose.of(0, 0, 0, 0), ItemPosition.of(-1000, -10), 0.05);
        assertThat(commands.last).isEqualTo("turn -2.5");
        tracker.step(Pose.of(0, 0, 0, 0), ItemPosition.of(3000, 0), 0.05);
        assertThat(commands.last).isEqualTo("straight 400.0");
        tracker.step(Pose.of(0, 0, 0, 0), ItemPosition.of(1000, 300), 0.05);
        assertThat(commands.last).startsWith("curve");
        tracker.step(Pose.of(0, 0, 0, 0), ItemPosition.of(10, 0), 0.05);
        assertThat(commands.last).isEqualTo("stop");
    }

    /**
     * Following a velocity steers the point 50 mm ahead of the axle: after a short turn it
     * moves at the velocity asked for, sideways to the start heading included.
     */
    @Test
    void followingAVelocityMovesThePointAheadOfTheAxleAtThatVelocity() {
        double ahead = IRobotCreate.AVOIDANCE.referenceAheadMm();
        for (double[] velocity : new double[][] {{200, 0}, {0, 150}, {-100, 100}, {-200, 0}}) {
            CreateModel model = new CreateModel(CreateModel.Settings.CREATE_1, Pose.of(0, 0, 0, 0));
            CreateTracker tracker = new CreateTracker(GAINS, model.kinematics(), model, ahead);
            double[] before = new double[2];
            for (int step = 0; step < 80; step++) {
                if (step == 60) {
                    before = pointAhead(model.pose(), ahead);
                }
                tracker.followVelocity(model.pose(), velocity[0], velocity[1], ItemPosition.ORIGIN, 0.05);
                for (int i = 0; i < 5; i++) {
                    model.step(0.01, org.starl.runtime.platform.Disturbance.NONE, RandomSource.seeded(0));
                }
            }
            double[] after = pointAhead(model.pose(), ahead);
            // Over the last second.
            assertThat((after[0] - before[0]) / 1.0).as("vx for %s", java.util.Arrays.toString(velocity))
                    .isCloseTo(velocity[0], org.assertj.core.data.Offset.offset(15.0));
            assertThat((after[1] - before[1]) / 1.0).as("vy for %s", java.util.Arrays.toString(velocity))
                    .isCloseTo(velocity[1], org.assertj.core.data.Offset.offset(15.0));
        }
    }

    private static double[] pointAhead(Pose pose, double aheadMm) {
        return new double[] {pose.position().x() + aheadMm * Math.cos(pose.yawRad()),
                pose.position().y() + aheadMm * Math.sin(pose.yawRad())};
    }

    /** Records the tracker's last command. */
    static final class RecordingActuators implements CreateActuators {
        String last = "";

        @Override
        public void straight(double speedMmPerS) {
            last = "straight " + speedMmPerS;
        }

        @Override
        public void turn(double rateRadPerS) {
            last = "turn " + rateRadPerS;
        }

        @Override
        public void curve(double speedMmPerS, double radiusMm) {
            last = "curve " + speedMmPerS + " " + radiusMm;
        }

        @Override
        public void stop() {
            last = "stop";
        }
    }
}
