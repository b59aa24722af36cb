package org.starl.platforms.ardrone2;

import org.starl.platforms.ardrone2.control.FlightState;
import static org.assertj.core.api.Assertions.assertThat;

import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import org.junit.jupiter.api.Test;
import org.starl.runtime.geom.BoxObstacle;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.plan.PlannerSettings;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.util.Lists;
import org.starl.runtime.vars.ControlFlags;

/** The runtime's controller with this platform: D1–A1 on every record, in wind; and the paper's drift into the wall. */
class ReachAvoidSemanticsTest {
    static final long SLACK_MICROS = 1_000_000;
    /**
     * Clearance from the unsafe set a start needs in the design wind to be sure of reaching:
     * the take-off drift (docs/platforms.md: p99 about 0.8 m) plus q_d, rounded.
     */
    static final double TAKE_OFF_CLEARANCE_MM = 1000;

    @Property(tries = 20)
    void flagsFollowTheSemanticsFromLandedStartsInTheDesignWind(
            @ForAll @DoubleRange(min = 400, max = 2000) double startX, @ForAll @DoubleRange(min = 400, max = 2600) double startY,
            @ForAll @DoubleRange(min = 400, max = 4600) double targetX, @ForAll @DoubleRange(min = 400, max = 2600) double targetY,
            @ForAll @DoubleRange(min = 500, max = 2500) double targetZ,
            @ForAll @DoubleRange(min = -3.14, max = 3.14) double windDirection) {
        DroneClosedLoop loop = new DroneClosedLoop(Pose.of(startX, startY, 0, 0), 23);
        loop.wind(new GustWind(ArDrone2.DESIGN_WIND_MEAN_MM_PER_S, windDirection, ArDrone2.DESIGN_GUST_SIGMA_MM_PER_S,
                RandomSource.seeded(29)));
        ItemPosition target = new ItemPosition(targetX, targetY, targetZ);
        loop.doReachAvoid(target, WallTourTest.WALL);
        loop.runFor(40);
        loop.recorder.assertSemantics(DroneClosedLoop.WORLD, loop.parameters.qdMm(), loop.parameters.dtMicros(),
                loop.clock.nowMicros(), SLACK_MICROS);
        ControlFlags end = loop.holder.flags();
        assertThat(end.active()).as("after 40 s the drone has reached, failed or given up").isFalse();
        // Taking off, the drone drifts with the wind (the firmware's hover holds no position) up to
        // TAKE_OFF_DRIFT_MM: a start closer to the wall than that may fail, as in the paper. The
        // world's boundary stops a drifting drone too (a start at (400, 400) blown towards y = 0
        // was found to end there), so it needs the same clearance.
        ItemPosition max = DroneClosedLoop.WORLD.max();
        boolean startClear = WallTourTest.WALL.distanceMm(ItemPosition.of(startX, startY), 3) >= TAKE_OFF_CLEARANCE_MM
                && Math.min(Math.min(startX, max.x() - startX), Math.min(startY, max.y() - startY)) >= TAKE_OFF_CLEARANCE_MM;
        if (startClear
                && WallTourTest.WALL.distanceMm(target, 3) > loop.parameters.radiusMm() + new ArDrone2().pathMarginMm()) {
            assertThat(end.done()).as("a reachable target is reached: %s", target).isTrue();
        }
    }

    @Test
    void aDroneDoneAtItsTargetIsKeptThereInTheDesignWind() {
        DroneClosedLoop loop = new DroneClosedLoop(Pose.of(1500, 1000, 0, 0), 37);
        ItemPosition target = new ItemPosition(1850, 1000, 1000);
        loop.doReachAvoid(target, WallTourTest.WALL);
        assertThat(loop.runUntilDoneOrFailed(20)).isPositive();
        assertThat(loop.holder.flags().done()).isTrue();
        // A hovering drone would drift off with this wind; the controller keeps stepping the tracker to the target.
        loop.wind(new GustWind(ArDrone2.DESIGN_WIND_MEAN_MM_PER_S, 0, ArDrone2.DESIGN_GUST_SIGMA_MM_PER_S,
                RandomSource.seeded(5)));
        double farthestMm = 0;
        for (int step = 0; step < 1500; step++) {
            loop.runFor(0.01);
            farthestMm = Math.max(farthestMm, loop.plant.pose().position().distance(target));
        }
        assertThat(farthestMm).as("farthest from the target in 15 s of wind").isLessThanOrEqualTo(loop.parameters.qdMm());
        assertThat(loop.holder.flags()).isEqualTo(new ControlFlags(false, true, false));
    }

    @Test
    void windTheDroneCannotFightPushesItIntoTheUnsafeSetAndFailedIsSet() {
        // Paper §4: a drone done at its target drifts in the wind into the wall. Ours is kept at its target
        // while its tilt limit allows: g tan 12° is 2.1 m/s², a 5 m/s wind's drag (0.21 kg/s on 0.42 kg) 2.5 m/s².
        // The rig has no contact, so the unsafe region reaches the world's far side: a drone blown
        // into it stays in it, as one pressed against a wall would, instead of passing through.
        Obstacles wall = new Obstacles(Lists.of(new BoxObstacle(new ItemPosition(2300, 0, 0),
                new ItemPosition(5000, 2000, 3000))));
        DroneClosedLoop loop = new DroneClosedLoop(Pose.of(1500, 1000, 0, 0), 31);
        loop.doReachAvoid(new ItemPosition(1850, 1000, 1000), wall);
        assertThat(loop.runUntilDoneOrFailed(20)).isPositive();
        assertThat(loop.holder.flags().done()).isTrue();
        loop.wind(new GustWind(5000, 0, 0, RandomSource.seeded(1)));
        loop.runFor(15);
        assertThat(loop.holder.flags().failed()).as("crossed for d_t").isTrue();
        assertThat(loop.holder.flags().done()).as("done stays until the next call").isTrue();
        assertThat(loop.holder.flags().active()).isFalse();
        loop.recorder.assertSemantics(DroneClosedLoop.WORLD, loop.parameters.qdMm(), loop.parameters.dtMicros(),
                loop.clock.nowMicros(), SLACK_MICROS);
    }

    @Test
    void aTargetInsideTheWallGivesUpAndTheDroneStaysOnTheGround() {
        DroneClosedLoop loop = new DroneClosedLoop(Pose.of(1000, 1000, 0, 0), 3);
        loop.doReachAvoid(new ItemPosition(2500, 1000, 1000), WallTourTest.WALL);
        loop.runFor(3);
        assertThat(loop.holder.flags()).isEqualTo(ControlFlags.GAVE_UP);
        assertThat(loop.plant.flightState()).isEqualTo(FlightState.LANDED);
    }
}
