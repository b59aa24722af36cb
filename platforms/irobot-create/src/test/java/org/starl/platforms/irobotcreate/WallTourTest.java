package org.starl.platforms.irobotcreate;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import org.starl.runtime.geom.BoxObstacle;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.platform.Platform;
import org.starl.runtime.util.Lists;

/**
 * The paper's first experiment on the Create: world 5000 × 3000 mm, a wall x 2300–2700,
 * y 0–2000, the tour A(1000,1000) → B(4000,1000) → C(4000,2500) → D(1000,2500). The
 * runtime's controller plans with this platform's tracker and model, then drives the plant
 * with the same tracker; every leg ends with done, the flags following D1–A1.
 */
class WallTourTest {
    private static final Obstacles WALL = new Obstacles(Lists.of(
            new BoxObstacle(new ItemPosition(2300, 0, 0), new ItemPosition(2700, 2000, 3000))));
    private static final ItemPosition[] TOUR = {
        ItemPosition.of(1000, 1000), ItemPosition.of(4000, 1000), ItemPosition.of(4000, 2500), ItemPosition.of(1000, 2500)};
    /** Time allowed per leg: the longest leg, around the wall, is under 6 m (15 s at 400 mm/s) plus turns and d_t. */
    private static final double LEG_LIMIT_S = 40;
    private static final long SLACK_MICROS = 1_000_000;

    @Test
    void theCreateCompletesTheWallTour() {
        tour(null, 11);
    }

    @Test
    void theCreateCompletesTheWallTourWithANoisyPlant() {
        tour(CreateModel.Settings.CREATE_1.withNoise(0.05), 12);
    }

    private void tour(CreateModel.Settings noisyPlant, long seed) {
        Platform platform = new IRobotCreate();
        Pose pose = Pose.of(TOUR[0].x(), TOUR[0].y(), 0, 0);
        for (int leg = 1; leg < TOUR.length; leg++) {
            CreateClosedLoop loop = noisyPlant == null ? new CreateClosedLoop(platform, pose, seed + leg)
                    : new CreateClosedLoop(platform, new CreateModel(noisyPlant, pose), seed + leg);
            ItemPosition target = TOUR[leg];
            loop.doReachAvoid(target, WALL);
            double took = loop.runUntilDoneOrFailed(LEG_LIMIT_S);
            loop.runFor(2);
            assertThat(loop.holder.flags().done()).as("leg %d to %s done (after %.1f s; plans %s)", leg, target, took,
                    loop.recorder.plans()).isTrue();
            assertThat(loop.holder.flags().failed()).as("leg %d never near the wall", leg).isFalse();
            assertThat(loop.holder.currentPos().planarDistance(target)).isLessThanOrEqualTo(loop.parameters.qdMm());
            loop.recorder.assertSemantics(CreateClosedLoop.WORLD, loop.parameters.qdMm(), loop.parameters.dtMicros(),
                    loop.clock.nowMicros(), SLACK_MICROS);
            System.out.printf("wall tour%s, leg %d to %s: done after %.1f s, plans %s%n",
                    noisyPlant == null ? "" : " (noisy plant)", leg, target, took, loop.recorder.plans());
            pose = loop.plant.pose();
        }
    }
}
