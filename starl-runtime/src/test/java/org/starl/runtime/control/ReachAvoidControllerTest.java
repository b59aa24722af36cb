package org.starl.runtime.control;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import org.junit.jupiter.api.Test;
import org.starl.runtime.avoid.NeighbourSource;
import org.starl.runtime.geom.BoxObstacle;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.plan.PlannerSettings;
import org.starl.runtime.platform.Disturbance;
import org.starl.runtime.vars.ControlFlags;
import org.starl.runtime.testplants.ClosedLoop;
import org.starl.runtime.testplants.DoubleIntegrator;
import org.starl.runtime.testplants.Unicycle;

class ReachAvoidControllerTest {
    private static final long SLACK_MICROS = 1_000_000;
    private static final Obstacles WALL = new Obstacles(List.of(
            new BoxObstacle(new ItemPosition(2300, 0, 0), new ItemPosition(2700, 2000, 3000))));

    @Property(tries = 40)
    void groundRobotFlagsFollowTheSemanticsFromRandomStartsAndTargets(
            @ForAll @DoubleRange(min = 300, max = 2000) double startX, @ForAll @DoubleRange(min = 300, max = 2700) double startY,
            @ForAll @DoubleRange(min = -3.1, max = 3.1) double heading,
            @ForAll @DoubleRange(min = 300, max = 4700) double targetX, @ForAll @DoubleRange(min = 300, max = 2700) double targetY) {
        ClosedLoop loop = new ClosedLoop(new Unicycle(), Pose.of(startX, startY, 0, heading), 17);
        ItemPosition target = ItemPosition.of(targetX, targetY);
        loop.doReachAvoid(target, WALL);
        loop.runFor(40);
        loop.recorder.assertSemantics(ClosedLoop.WORLD, loop.parameters.qdMm(), loop.parameters.dtMicros(),
                loop.clock.nowMicros(), SLACK_MICROS);
        if (WALL.distanceMm(target, 2) > loop.parameters.radiusMm() + PlannerSettings.DEFAULT.marginMm()) {
            assertThat(loop.holder.flags().done()).as("a reachable target is reached").isTrue();
        }
    }

    @Property(tries = 25)
    void aerialRobotFlagsFollowTheSemanticsInWind(
            @ForAll @DoubleRange(min = 400, max = 2000) double startX, @ForAll @DoubleRange(min = 400, max = 2600) double startY,
            @ForAll @DoubleRange(min = 400, max = 4600) double targetX, @ForAll @DoubleRange(min = 400, max = 2600) double targetY,
            @ForAll @DoubleRange(min = -300, max = 300) double windX) {
        ClosedLoop loop = new ClosedLoop(new DoubleIntegrator(), Pose.of(startX, startY, 1000, 0), 23);
        loop.wind(new Disturbance(windX, 0, 0));
        ItemPosition target = new ItemPosition(targetX, targetY, 1000);
        loop.doReachAvoid(target, WALL);
        loop.runFor(40);
        loop.recorder.assertSemantics(ClosedLoop.WORLD.withDims(3), loop.parameters.qdMm(), loop.parameters.dtMicros(),
                loop.clock.nowMicros(), SLACK_MICROS);
        ControlFlags end = loop.holder.flags();
        assertThat(end.active()).as("after 40 s the robot has reached, failed or given up").isFalse();
    }

    @Test
    void reachesATargetAroundTheWallAndSetsDone() {
        ClosedLoop loop = new ClosedLoop(new Unicycle(), Pose.of(1000, 1000, 0, 0), 1);
        loop.doReachAvoid(ItemPosition.of(4000, 1000), WALL);
        loop.runFor(0.2);
        assertThat(loop.holder.flags().active()).isTrue();
        loop.runFor(40);
        assertThat(loop.holder.flags().done()).isTrue();
        assertThat(loop.holder.flags().active()).isFalse();
        assertThat(loop.holder.currentPos().planarDistance(ItemPosition.of(4000, 1000)))
                .isLessThanOrEqualTo(loop.parameters.qdMm());
        assertThat(loop.recorder.plans()).containsExactly("found " + loop.recorder.plans().get(0).substring(6));
    }

    @Test
    void anUnreachableTargetGivesUpAndClearsActive() {
        ClosedLoop loop = new ClosedLoop(new Unicycle(), Pose.of(1000, 1000, 0, 0), 2);
        loop.doReachAvoid(ItemPosition.of(2500, 1000), WALL);
        loop.runFor(2);
        assertThat(loop.holder.flags()).isEqualTo(ControlFlags.GAVE_UP);
        assertThat(loop.recorder.plans()).hasSize(1).allMatch(plan -> plan.startsWith("gave up"));
        assertThat(loop.plant.speedMmPerS()).isZero();
    }

    @Test
    void windPushingTheRobotIntoTheUnsafeSetSetsFailedAndItStaysSet() {
        Obstacles strip = new Obstacles(List.of(new BoxObstacle(new ItemPosition(-100_000, -100_000, 0), new ItemPosition(100_000, 400, 3000))));
        ClosedLoop loop = new ClosedLoop(new DoubleIntegrator(), Pose.of(2000, 1500, 1000, 0), 3);
        loop.doReachAvoid(new ItemPosition(2000, 1500, 1000), strip);
        loop.runFor(2);
        assertThat(loop.holder.flags().done()).isTrue();
        // A storm blows the hovering robot south, into the strip; done stays, failed follows.
        loop.wind(new Disturbance(0, -4000, 0));
        loop.runFor(6);
        assertThat(loop.holder.flags().failed()).isTrue();
        assertThat(loop.holder.flags().done()).isTrue();
        assertThat(loop.holder.flags().active()).isFalse();
    }

    @Test
    void anotherCallRestartsTheFlagsAndThePlan() {
        ClosedLoop loop = new ClosedLoop(new Unicycle(), Pose.of(1000, 1000, 0, 0), 4);
        loop.doReachAvoid(ItemPosition.of(1500, 1000), Obstacles.NONE);
        loop.runFor(10);
        assertThat(loop.holder.flags().done()).isTrue();
        loop.doReachAvoid(ItemPosition.of(1500, 2000), Obstacles.NONE);
        loop.runFor(0.01);
        assertThat(loop.holder.flags().active()).isTrue();
        assertThat(loop.holder.flags().done()).isFalse();
        loop.runFor(15);
        assertThat(loop.holder.flags().done()).isTrue();
        assertThat(loop.holder.currentPos().planarDistance(ItemPosition.of(1500, 2000))).isLessThanOrEqualTo(50);
    }

    @Test
    void haltStopsTheRobotAndClearsActive() {
        ClosedLoop loop = new ClosedLoop(new Unicycle(), Pose.of(1000, 1000, 0, 0), 5);
        loop.doReachAvoid(ItemPosition.of(4000, 1000), Obstacles.NONE);
        loop.runFor(2);
        assertThat(loop.plant.speedMmPerS()).isPositive();
        loop.controller.halt();
        ItemPosition stoppedAt = loop.plant.pose().position();
        loop.runFor(5);
        assertThat(loop.holder.flags().active()).isFalse();
        assertThat(loop.plant.pose().position()).isEqualTo(stoppedAt);
    }

    @Test
    void losingThePositionFeedHoldsTheRobotAndClearsActiveUntilItReturns() {
        ClosedLoop loop = new ClosedLoop(new Unicycle(), Pose.of(1000, 1000, 0, 0), 6);
        loop.doReachAvoid(ItemPosition.of(4000, 1000), Obstacles.NONE);
        loop.runFor(2);
        assertThat(loop.holder.flags().active()).isTrue();
        loop.clock.execute(loop.controller::positionLost);
        loop.runFor(0.2);
        assertThat(loop.holder.flags()).isEqualTo(ControlFlags.IDLE);
        ItemPosition heldAt = loop.plant.pose().position();
        loop.runFor(3);
        assertThat(loop.plant.pose().position()).isEqualTo(heldAt);
        loop.clock.execute(loop.controller::positionRegained);
        loop.runFor(0.2);
        assertThat(loop.holder.flags().active()).isTrue();
        loop.runFor(20);
        assertThat(loop.holder.flags().done()).isTrue();
        loop.recorder.assertSemantics(ClosedLoop.WORLD, loop.parameters.qdMm(), loop.parameters.dtMicros(),
                loop.clock.nowMicros(), SLACK_MICROS);
    }

    /** A robot standing still at {@code (x, y)}, id 0, radius 150 mm. */
    private static NeighbourSource standingAt(double x, double y) {
        return standingAt(new double[][] {{x, y}});
    }

    @Test
    void aTargetAnotherRobotStandsOnIsGivenUpAsBlockedAndTheRobotNeverRunsIntoIt() {
        ClosedLoop loop = new ClosedLoop(new Unicycle(), Pose.of(1000, 1000, 0, 0), 3, standingAt(1800, 1000));
        double[] closest = {Double.POSITIVE_INFINITY};
        loop.clock.schedulePeriodic(0, 10_000, () -> closest[0] = Math.min(closest[0],
                loop.plant.pose().position().planarDistance(ItemPosition.of(1800, 1000))));
        loop.doReachAvoid(ItemPosition.of(1800, 1000), Obstacles.NONE);
        loop.runFor(30);
        assertThat(loop.holder.flags()).isEqualTo(ControlFlags.GAVE_UP);
        assertThat(loop.holder.blocked()).isTrue();
        assertThat(loop.recorder.plans()).last().isEqualTo("gave up: " + ReachAvoidController.BLOCKED);
        assertThat(closest[0]).as("centre distance to the robot on the target, mm")
                .isGreaterThan(2 * 150 - 1);
        loop.recorder.assertSemantics(ClosedLoop.WORLD, loop.parameters.qdMm(), loop.parameters.dtMicros(),
                loop.clock.nowMicros(), SLACK_MICROS);

        loop.doReachAvoid(ItemPosition.of(1000, 2000), Obstacles.NONE);
        loop.runFor(0.1);
        assertThat(loop.holder.blocked()).as("the next call clears blocked").isFalse();
        loop.runFor(20);
        assertThat(loop.holder.flags().done()).isTrue();
    }

    /** Robots standing still at {@code centres}, ids 0, 1, ..., radius 150 mm. */
    private static NeighbourSource standingAt(double[][] centres) {
        return (atX, atY, rangeMm, into) -> {
            for (int id = 0; id < centres.length; id++) {
                if (Math.hypot(centres[id][0] - atX, centres[id][1] - atY) <= rangeMm) {
                    into.add(id, centres[id][0], centres[id][1], 0, 0, 0, 150);
                }
            }
        };
    }

    @Test
    void aRobotInAPocketOfStandingRobotsGivesUpBlockedThenPlansRoundThemAndArrives() {
        // A cup of standing robots open to the left, the robot inside it facing the bottom, its target beyond.
        double[][] cup = {{1700, 2000}, {1620, 2400}, {1620, 1600}, {1350, 2700}, {1350, 1300}};
        ClosedLoop loop = new ClosedLoop(new Unicycle(), Pose.of(1200, 2000, 0, 0), 6, standingAt(cup));
        double[] closest = {Double.POSITIVE_INFINITY};
        loop.clock.schedulePeriodic(0, 10_000, () -> {
            for (double[] centre : cup) {
                closest[0] = Math.min(closest[0],
                        loop.plant.pose().position().planarDistance(ItemPosition.of(centre[0], centre[1])));
            }
        });
        ItemPosition target = ItemPosition.of(4000, 2000);
        loop.doReachAvoid(target, Obstacles.NONE);
        loop.runFor(30);
        assertThat(loop.holder.flags()).as("the straight leg runs into the cup's bottom").isEqualTo(ControlFlags.GAVE_UP);
        assertThat(loop.holder.blocked()).isTrue();

        loop.doReachAvoid(target, Obstacles.NONE);
        loop.runFor(60);
        assertThat(loop.holder.flags().done()).as("the retry plans round the standing robots").isTrue();
        assertThat(closest[0]).as("centre distance to the nearest standing robot, mm").isGreaterThan(2 * 150 - 1);
        loop.recorder.assertSemantics(ClosedLoop.WORLD, loop.parameters.qdMm(), loop.parameters.dtMicros(),
                loop.clock.nowMicros(), SLACK_MICROS);
    }

    @Test
    void aRobotStandingBesideThePathSteersTheRobotRoundItAndItArrives() {
        ClosedLoop loop = new ClosedLoop(new Unicycle(), Pose.of(1000, 1000, 0, 0), 4, standingAt(2000, 1000));
        double[] closest = {Double.POSITIVE_INFINITY};
        loop.clock.schedulePeriodic(0, 10_000, () -> closest[0] = Math.min(closest[0],
                loop.plant.pose().position().planarDistance(ItemPosition.of(2000, 1000))));
        loop.doReachAvoid(ItemPosition.of(3500, 1000), Obstacles.NONE);
        loop.runFor(40);
        assertThat(loop.holder.flags().done()).isTrue();
        assertThat(closest[0]).isGreaterThan(2 * 150 - 1);
    }

    @Test
    void robotsOutOfReachChangeNothing() {
        ClosedLoop alone = new ClosedLoop(new Unicycle(), Pose.of(1000, 1000, 0, 0), 5);
        ClosedLoop watched = new ClosedLoop(new Unicycle(), Pose.of(1000, 1000, 0, 0), 5, standingAt(4900, 2900));
        for (ClosedLoop loop : List.of(alone, watched)) {
            loop.doReachAvoid(ItemPosition.of(4000, 1000), WALL);
            loop.runFor(30);
        }
        assertThat(watched.plant.pose()).isEqualTo(alone.plant.pose());
        assertThat(watched.recorder.plans()).isEqualTo(alone.recorder.plans());
    }
}
