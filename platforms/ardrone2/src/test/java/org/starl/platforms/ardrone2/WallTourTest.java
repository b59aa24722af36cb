package org.starl.platforms.ardrone2;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import org.starl.runtime.geom.BoxObstacle;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.util.Lists;

/** The paper's first experiment on the AR.Drone: the wall tour A → B → C → D with the runtime's controller. */
class WallTourTest {
    static final Obstacles WALL = new Obstacles(Lists.of(
            new BoxObstacle(new ItemPosition(2300, 0, 0), new ItemPosition(2700, 2000, 3000))));
    static final ItemPosition[] TOUR = {
        new ItemPosition(1000, 1000, 1000), new ItemPosition(4000, 1000, 1000),
        new ItemPosition(4000, 2500, 1000), new ItemPosition(1000, 2500, 1000)};
    static final Pose START = Pose.of(600, 600, 0, 0);
    /** Each leg, take-off included, is done within this. */
    static final double LEG_LIMIT_S = 30;
    /** Spin-up and climb to 1 m. */
    static final double TAKE_OFF_S = 3.0;

    @Test
    void solvesEveryLegOfTheWallTourInStillAir() {
        DroneClosedLoop loop = new DroneClosedLoop(START, 11);
        double[] took = new double[TOUR.length];
        for (int leg = 0; leg < TOUR.length; leg++) {
            loop.doReachAvoid(TOUR[leg], WALL);
            took[leg] = loop.runUntilDoneOrFailed(LEG_LIMIT_S);
            assertThat(loop.holder.flags().done()).as("done at %s", TOUR[leg]).isTrue();
            assertThat(loop.holder.flags().failed()).as("failed at %s", TOUR[leg]).isFalse();
        }
        // Paper §4: slow to the first point, which needs a take-off, quick to C, which needs none.
        assertThat(took[0]).isGreaterThan(TAKE_OFF_S);
        assertThat(took[2]).isLessThan(took[0]);
        loop.runFor(1);
        loop.recorder.assertSemantics(DroneClosedLoop.WORLD, loop.parameters.qdMm(), loop.parameters.dtMicros(),
                loop.clock.nowMicros(), 1_000_000);
    }

    @Test
    void solvesTheWallTourInTheDesignWind() {
        RandomSource random = RandomSource.seeded(5);
        DroneClosedLoop loop = new DroneClosedLoop(START, 12);
        loop.wind(new GustWind(ArDrone2.DESIGN_WIND_MEAN_MM_PER_S, 0.7, ArDrone2.DESIGN_GUST_SIGMA_MM_PER_S, random));
        for (ItemPosition point : TOUR) {
            loop.doReachAvoid(point, WALL);
            assertThat(loop.runUntilDoneOrFailed(LEG_LIMIT_S)).as("seconds to done at %s", point).isPositive();
            assertThat(loop.holder.flags().done()).as("done at %s", point).isTrue();
        }
        loop.recorder.assertSemantics(DroneClosedLoop.WORLD, loop.parameters.qdMm(), loop.parameters.dtMicros(),
                loop.clock.nowMicros(), 1_000_000);
    }
}
