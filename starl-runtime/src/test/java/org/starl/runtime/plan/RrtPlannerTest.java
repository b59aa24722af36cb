package org.starl.runtime.plan;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import net.jqwik.api.Assume;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import net.jqwik.api.constraints.IntRange;
import org.junit.jupiter.api.Test;
import org.starl.runtime.geom.BoxObstacle;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacle;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.geom.RoundObstacle;
import org.starl.runtime.geom.Workspace;
import org.starl.runtime.platform.Disturbance;
import org.starl.runtime.platform.Platform;
import org.starl.runtime.platform.PlantModel;
import org.starl.runtime.platform.PlatformParameters;
import org.starl.runtime.platform.WaypointTracker;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.testplants.DoubleIntegrator;
import org.starl.runtime.testplants.Unicycle;

class RrtPlannerTest {
    /** The paper's first experiment: a 5000 x 3000 mm world with a wall from below. */
    static final Workspace WORLD = new Workspace(ItemPosition.ORIGIN, new ItemPosition(5000, 3000, 3000), 2);
    static final Obstacles WALL = new Obstacles(List.of(
            new BoxObstacle(new ItemPosition(2300, 0, 0), new ItemPosition(2700, 2000, 3000))));
    static final ItemPosition A = ItemPosition.of(1000, 1000);
    static final ItemPosition B = ItemPosition.of(4000, 1000);
    static final ItemPosition C = ItemPosition.of(4000, 2500);
    static final ItemPosition D = ItemPosition.of(1000, 2500);

    private final RrtPlanner planner = new RrtPlanner();

    private PlanResult plan(Platform platform, Pose start, ItemPosition target, Obstacles unsafe, long seed) {
        PlanRequest request = new PlanRequest(platform, platform.defaults(), WORLD, start, target, unsafe,
                PlannerSettings.DEFAULT);
        return planner.plan(request, RandomSource.seeded(seed), () -> false);
    }

    /** Follows the way-points as the controller does and returns every position the robot passes. */
    private static List<ItemPosition> follow(Platform platform, Pose start, List<ItemPosition> waypoints, int dims) {
        PlatformParameters parameters = platform.defaults();
        PlantModel plant = platform.newPlant(parameters, start);
        WaypointTracker tracker = platform.newTracker(parameters, plant.actuators());
        List<ItemPosition> path = new java.util.ArrayList<>();
        path.add(plant.pose().position());
        int next = 0;
        Workspace workspace = WORLD.withDims(dims);
        for (int step = 0; step < 4000; step++) {
            ItemPosition here = plant.pose().position();
            if (next < waypoints.size() - 1
                    && workspace.distance(here, waypoints.get(next)) <= parameters.waypointToleranceMm()) {
                next++;
            }
            if (next == waypoints.size() - 1 && workspace.distance(here, waypoints.get(next)) <= parameters.qdMm() / 2) {
                break;
            }
            tracker.step(plant.pose(), waypoints.get(next), parameters.controlPeriodS());
            for (int sub = 0; sub < 5; sub++) {
                plant.step(parameters.controlPeriodS() / 5, Disturbance.NONE, RandomSource.seeded(0));
                path.add(plant.pose().position());
            }
        }
        return path;
    }

    @Property(tries = 60)
    void everyPathStartsAtTheRobotStaysClearAndEndsInTheTargetBall(
            @ForAll @DoubleRange(min = 300, max = 4700) double sx, @ForAll @DoubleRange(min = 300, max = 2700) double sy,
            @ForAll @DoubleRange(min = 300, max = 4700) double tx, @ForAll @DoubleRange(min = 300, max = 2700) double ty,
            @ForAll long seed) {
        Unicycle unicycle = new Unicycle();
        double radius = unicycle.defaults().radiusMm();
        ItemPosition start = ItemPosition.of(sx, sy);
        ItemPosition target = ItemPosition.of(tx, ty);
        Assume.that(WALL.distanceMm(start, 2) > radius + PlannerSettings.DEFAULT.marginMm());
        Assume.that(WALL.distanceMm(target, 2) > radius + PlannerSettings.DEFAULT.marginMm());
        PlanResult result = plan(unicycle, new Pose(start, 0), target, WALL, seed);
        assertThat(result).isInstanceOf(PlanResult.Found.class);
        List<ItemPosition> waypoints = ((PlanResult.Found) result).waypoints();
        assertThat(waypoints.get(waypoints.size() - 1)).isEqualTo(target);
        List<ItemPosition> path = follow(unicycle, new Pose(start, 0), waypoints, 2);
        assertThat(path.get(0)).isEqualTo(start);
        for (ItemPosition p : path) {
            assertThat(WALL.distanceMm(p, 2)).as("clearance at %s", p).isGreaterThanOrEqualTo(radius);
        }
        assertThat(path.get(path.size() - 1).planarDistance(target)).isLessThanOrEqualTo(unicycle.defaults().qdMm());
    }

    @Test
    void theWallTourSolvesEveryLegOnBothTestPlatforms() {
        List<ItemPosition> tour = List.of(A, B, C, D, A);
        for (Platform platform : List.of(new Unicycle(), new DoubleIntegrator())) {
            for (int leg = 0; leg + 1 < tour.size(); leg++) {
                PlanResult result = plan(platform, new Pose(tour.get(leg), 0), tour.get(leg + 1), WALL, leg);
                assertThat(result).as("%s leg %d", platform.name(), leg).isInstanceOf(PlanResult.Found.class);
            }
        }
    }

    @Test
    void theLegAroundTheWallIsNearlyAsShortAsTheGeometricOptimum() {
        // Around the wall's top corners, keeping radius + margin: about 3,985 mm for a disc robot.
        int runs = 50;
        double[] lengths = new double[runs];
        for (int run = 0; run < runs; run++) {
            lengths[run] = ((PlanResult.Found) plan(new Unicycle(), new Pose(A, 0), B, WALL, run)).lengthMm();
        }
        java.util.Arrays.sort(lengths);
        // The aim: no more than 5% longer than OMPL's geometric 3,985 mm.
        assertThat(lengths[runs / 2]).isLessThan(3985 * 1.05);
        assertThat(lengths[runs - 1]).as("the longest of %d", runs).isLessThan(3985 * 1.10);
    }

    @Test
    void aColumnInTheWayIsPassedCloselyAndSafely() {
        Unicycle unicycle = new Unicycle();
        double radius = unicycle.defaults().radiusMm();
        ItemPosition center = ItemPosition.of(2500, 1500);
        double columnRadius = 500;
        Obstacles column = new Obstacles(List.of(RoundObstacle.column(center, columnRadius)));
        ItemPosition start = ItemPosition.of(1000, 1500);
        ItemPosition target = ItemPosition.of(4000, 1500);
        // The shortest way keeps radius + margin from the circle: two tangents and an arc.
        double keep = columnRadius + radius + PlannerSettings.DEFAULT.marginMm();
        double d = start.planarDistance(center);
        double optimum = 2 * Math.sqrt(d * d - keep * keep) + keep * (Math.PI - 2 * Math.acos(keep / d));
        for (long seed = 0; seed < 5; seed++) {
            PlanResult result = plan(unicycle, new Pose(start, 0), target, column, seed);
            assertThat(result).as("seed %d", seed).isInstanceOf(PlanResult.Found.class);
            PlanResult.Found found = (PlanResult.Found) result;
            assertThat(found.lengthMm()).as("seed %d", seed).isLessThan(optimum * 1.10);
            for (ItemPosition p : follow(unicycle, new Pose(start, 0), found.waypoints(), 2)) {
                assertThat(column.distanceMm(p, 2)).as("clearance at %s", p).isGreaterThanOrEqualTo(radius);
            }
        }
    }

    @Test
    void aTargetAgainstTheWorldsSideIsReached() {
        // Layouts put robots against the world's sides: a patrol's square ends where it began.
        Unicycle unicycle = new Unicycle();
        double radius = unicycle.defaults().radiusMm();
        ItemPosition againstTheSide = ItemPosition.of(radius, 1500);
        PlanResult result = plan(unicycle, new Pose(ItemPosition.of(1000, 500), 0), againstTheSide, Obstacles.NONE, 1);
        assertThat(result).isInstanceOf(PlanResult.Found.class);
        List<ItemPosition> path = follow(unicycle, new Pose(ItemPosition.of(1000, 500), 0),
                ((PlanResult.Found) result).waypoints(), 2);
        assertThat(path.get(path.size() - 1).planarDistance(againstTheSide)).isLessThanOrEqualTo(unicycle.defaults().qdMm());
        for (ItemPosition p : path) {
            assertThat(WORLD.sideClearanceMm(p)).as("inside the world at %s", p).isGreaterThanOrEqualTo(radius - 1);
        }
    }

    @Test
    void aGapBetweenAWallAndTheWorldsSideNarrowerThanTwiceTheClearanceIsNoWay() {
        // The wall leaves 350 mm to the side y = 3000; the robot keeps 150 + 40 mm from both.
        Obstacles tallWall = new Obstacles(List.of(
                new BoxObstacle(new ItemPosition(2300, 0, 0), new ItemPosition(2700, 2650, 3000))));
        PlanResult result = plan(new Unicycle(), new Pose(A, 0), B, tallWall, 3);
        assertThat(result).isInstanceOf(PlanResult.GaveUp.class);
    }

    @Test
    void roundTheWallTheTautPathIsFoundWithoutATree() {
        PlanResult result = plan(new Unicycle(), new Pose(A, 0), B, WALL, 1);
        assertThat(result).isInstanceOf(PlanResult.Found.class);
        assertThat(result.nodes()).isEqualTo(1);
        List<ItemPosition> waypoints = ((PlanResult.Found) result).waypoints();
        assertThat(waypoints).hasSizeGreaterThan(1).endsWith(B);
        double radius = new Unicycle().defaults().radiusMm();
        for (ItemPosition p : follow(new Unicycle(), new Pose(A, 0), waypoints, 2)) {
            assertThat(WALL.distanceMm(p, 2)).as("clearance at %s", p).isGreaterThanOrEqualTo(radius);
        }
    }

    /** The test unicycle under another name, for a test to change one part of it. */
    private static class UnicycleUnder implements Platform {
        final Unicycle unicycle = new Unicycle();
        private final String name;

        UnicycleUnder(String name) {
            this.name = name;
        }

        @Override
        public String name() {
            return name;
        }

        @Override
        public PlatformParameters defaults() {
            return unicycle.defaults();
        }

        @Override
        public PlantModel newPlant(PlatformParameters parameters, Pose start) {
            return unicycle.newPlant(parameters, start);
        }

        @Override
        public WaypointTracker newTracker(PlatformParameters parameters, org.starl.runtime.platform.Actuators actuators) {
            return unicycle.newTracker(parameters, actuators);
        }
    }

    /**
     * A unicycle whose trackers note where each simulation starts and what it heads for: a
     * rollout makes a tracker of its own and steps it first from its start.
     */
    private static final class HeadingsNoted extends UnicycleUnder {
        final List<ItemPosition[]> lines = new java.util.ArrayList<>();

        HeadingsNoted() {
            super("headings-noted");
        }

        @Override
        public WaypointTracker newTracker(PlatformParameters parameters, org.starl.runtime.platform.Actuators actuators) {
            WaypointTracker tracker = super.newTracker(parameters, actuators);
            return new WaypointTracker() {
                private boolean stepped;

                @Override
                public void step(Pose current, ItemPosition waypoint, double dtS) {
                    if (!stepped) {
                        stepped = true;
                        lines.add(new ItemPosition[] {current.position(), waypoint});
                    }
                    tracker.step(current, waypoint, dtS);
                }

                @Override
                public void hold() {
                    tracker.hold();
                }
            };
        }
    }

    @Test
    void noSimulationHeadsForAPointWhoseStraightLineMeetsTheWall() {
        HeadingsNoted platform = new HeadingsNoted();
        double halfClearance = (platform.defaults().radiusMm() + PlannerSettings.DEFAULT.marginMm()) / 2;
        // Round the wall (the taut path and its shortcut), then into a pen that no path enters: a tree
        // grown to its limit, each new node trying the target.
        Obstacles pen = new Obstacles(List.of(
                new BoxObstacle(new ItemPosition(3500, 500, 0), new ItemPosition(4500, 600, 3000)),
                new BoxObstacle(new ItemPosition(3500, 1400, 0), new ItemPosition(4500, 1500, 3000)),
                new BoxObstacle(new ItemPosition(3500, 500, 0), new ItemPosition(3600, 1500, 3000)),
                new BoxObstacle(new ItemPosition(4400, 500, 0), new ItemPosition(4500, 1500, 3000))));
        assertThat(plan(platform, new Pose(A, 0), B, WALL, 1)).isInstanceOf(PlanResult.Found.class);
        int roundTheWall = platform.lines.size();
        assertThat(plan(platform, new Pose(A, 0), ItemPosition.of(4000, 1000), pen, 1))
                .isInstanceOf(PlanResult.GaveUp.class);
        assertThat(platform.lines.size()).isGreaterThan(roundTheWall + 100);
        for (int i = 0; i < platform.lines.size(); i++) {
            ItemPosition[] line = platform.lines.get(i);
            Obstacles unsafe = i < roundTheWall ? WALL : pen;
            assertThat(org.starl.runtime.geom.Clearance.segmentClear(line[0], line[1], unsafe, 2, halfClearance))
                    .as("simulation %d, from %s towards %s", i, line[0], line[1]).isTrue();
        }
    }

    @Test
    void aTargetInsideAnObstacleGivesUpAtOnce() {
        PlanResult result = plan(new Unicycle(), new Pose(A, 0), ItemPosition.of(2500, 500), WALL, 1);
        assertThat(result).isInstanceOf(PlanResult.GaveUp.class);
        assertThat(((PlanResult.GaveUp) result).reason()).contains("inside the unsafe set");
    }

    @Test
    void aWalledOffTargetGivesUp() {
        Obstacles pen = new Obstacles(List.of(
                new BoxObstacle(new ItemPosition(3500, 500, 0), new ItemPosition(4500, 600, 3000)),
                new BoxObstacle(new ItemPosition(3500, 1400, 0), new ItemPosition(4500, 1500, 3000)),
                new BoxObstacle(new ItemPosition(3500, 500, 0), new ItemPosition(3600, 1500, 3000)),
                new BoxObstacle(new ItemPosition(4400, 500, 0), new ItemPosition(4500, 1500, 3000))));
        PlanResult result = plan(new Unicycle(), new Pose(A, 0), ItemPosition.of(4000, 1000), pen, 1);
        assertThat(result).isInstanceOf(PlanResult.GaveUp.class);
        assertThat(result.nodes()).isGreaterThan(100);
    }

    @Test
    void aStartAlreadyInTheTargetBallIsOneWaypoint() {
        PlanResult result = plan(new Unicycle(), new Pose(A, 0), ItemPosition.of(1010, 1000), WALL, 1);
        assertThat(((PlanResult.Found) result).waypoints()).containsExactly(ItemPosition.of(1010, 1000));
    }

    @Test
    void theSameSeedGivesTheSamePlan() {
        PlanResult first = plan(new Unicycle(), new Pose(A, 0), B, WALL, 99);
        PlanResult second = plan(new Unicycle(), new Pose(A, 0), B, WALL, 99);
        assertThat(second).isEqualTo(first);
    }

    @Property(tries = 40)
    void aPlannerThatPlannedForOthersOnTheSameMapPlansAsAFreshOne(
            @ForAll @DoubleRange(min = 300, max = 4700) double sx, @ForAll @DoubleRange(min = 300, max = 2700) double sy,
            @ForAll @DoubleRange(min = 300, max = 4700) double tx, @ForAll @DoubleRange(min = 300, max = 2700) double ty,
            @ForAll long seed) {
        Unicycle unicycle = new Unicycle();
        Pose start = new Pose(ItemPosition.of(sx, sy), 0);
        ItemPosition target = ItemPosition.of(tx, ty);
        // This test's planner has planned the wall tour's legs (the map's corner graphs) before.
        for (ItemPosition[] leg : new ItemPosition[][] {{A, B}, {B, C}, {C, D}, {D, A}}) {
            plan(unicycle, new Pose(leg[0], 0), leg[1], WALL, seed);
        }
        PlanRequest request = new PlanRequest(unicycle, unicycle.defaults(), WORLD, start, target, WALL,
                PlannerSettings.DEFAULT);
        PlanResult fresh = new RrtPlanner().plan(request, RandomSource.seeded(seed), () -> false);
        assertThat(planner.plan(request, RandomSource.seeded(seed), () -> false)).isEqualTo(fresh);
    }

    @Test
    void theKdTreeFindsTheTrueNearestNeighbour() {
        RandomSource random = RandomSource.seeded(8);
        KdTree tree = new KdTree(3, 4);
        double[][] points = new double[2000][];
        for (int i = 0; i < points.length; i++) {
            points[i] = new double[] {random.nextDouble(0, 1000), random.nextDouble(0, 1000), random.nextDouble(0, 1000)};
            assertThat(tree.add(points[i][0], points[i][1], points[i][2])).isEqualTo(i);
        }
        for (int query = 0; query < 300; query++) {
            double x = random.nextDouble(-100, 1100);
            double y = random.nextDouble(-100, 1100);
            double z = random.nextDouble(-100, 1100);
            int best = 0;
            for (int i = 1; i < points.length; i++) {
                if (squared(points[i], x, y, z) < squared(points[best], x, y, z)) {
                    best = i;
                }
            }
            assertThat(squared(points[tree.nearest(x, y, z)], x, y, z)).isEqualTo(squared(points[best], x, y, z));
        }
    }

    private static double squared(double[] p, double x, double y, double z) {
        return (p[0] - x) * (p[0] - x) + (p[1] - y) * (p[1] - y) + (p[2] - z) * (p[2] - z);
    }

    @Test
    void theKdTreeAnswersAQueryTooFarForItsDistancesToSquare() {
        KdTree tree = new KdTree(2, 4);
        tree.add(0, 0, 0);
        tree.add(10, 0, 0);
        // Every squared distance overflows to infinity: a node is still found.
        assertThat(tree.nearest(1e200, 1e200, 0)).isBetween(0, 1);
    }

    /**
     * Extreme but finite starts and targets (a glitched fix of 1e200 mm, robots outside the world,
     * targets in far corners), random boxes, worlds from 0.4 to 20 m: the planner answers, and
     * never by failing. (A fix far outside the world once killed a robot's planner thread.)
     */
    @Property(tries = 200)
    void thePlannerAnswersExtremeRequestsWithoutFailing(
            @ForAll("coordinates") double startX, @ForAll("coordinates") double startY,
            @ForAll("coordinates") double targetX, @ForAll("coordinates") double targetY,
            @ForAll @DoubleRange(min = 400, max = 20_000) double side, @ForAll @IntRange(min = 0, max = 4) int boxes,
            @ForAll boolean aerial, @ForAll long seed) {
        RandomSource random = RandomSource.seeded(seed);
        Workspace world = new Workspace(ItemPosition.ORIGIN, new ItemPosition(side, side, 3000), aerial ? 3 : 2);
        List<Obstacle> unsafe = new java.util.ArrayList<>();
        for (int i = 0; i < boxes; i++) {
            double x = random.nextDouble(0, side);
            double y = random.nextDouble(0, side);
            unsafe.add(new BoxObstacle(new ItemPosition(x, y, 0), new ItemPosition(x + random.nextDouble(1, side / 3),
                    y + random.nextDouble(1, side / 3), 3000)));
        }
        Platform platform = aerial ? new DoubleIntegrator() : new Unicycle();
        PlanRequest request = new PlanRequest(platform, platform.defaults(), world,
                new Pose(new ItemPosition(startX, startY, aerial ? 1000 : 0), 0),
                new ItemPosition(targetX, targetY, aerial ? 1000 : 0), new Obstacles(unsafe),
                PlannerSettings.DEFAULT);
        PlanResult result = planner.plan(request, random.split(), () -> false);
        if (result instanceof PlanResult.GaveUp gaveUp) {
            assertThat(gaveUp.reason()).doesNotStartWith("the planner failed");
        }
    }

    @net.jqwik.api.Provide
    net.jqwik.api.Arbitrary<Double> coordinates() {
        return net.jqwik.api.Arbitraries.oneOf(net.jqwik.api.Arbitraries.doubles().between(-1e4, 3e4),
                net.jqwik.api.Arbitraries.of(0.0, -1e200, 1e200, 1e12, -5e6, Double.MAX_VALUE / 4));
    }

    /** A search that throws (here: a platform whose model cannot be made) gives the call up; the planner lives on. */
    @Test
    void aSearchThatFailsGivesTheCallUpWithTheFailureAsItsReason() {
        Platform broken = new UnicycleUnder("broken") {
            @Override
            public PlantModel newPlant(PlatformParameters parameters, Pose start) {
                throw new IllegalStateException("no model today");
            }
        };
        PlanResult result = plan(broken, new Pose(A, 0), B, WALL, 1);
        assertThat(result).isInstanceOf(PlanResult.GaveUp.class);
        assertThat(((PlanResult.GaveUp) result).reason())
                .isEqualTo("the planner failed: java.lang.IllegalStateException: no model today");
        assertThat(plan(new Unicycle(), new Pose(A, 0), B, WALL, 1)).isInstanceOf(PlanResult.Found.class);
    }
}
