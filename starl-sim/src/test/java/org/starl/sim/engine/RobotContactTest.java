package org.starl.sim.engine;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.BufferedWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.stream.Stream;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.ShrinkingMode;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Pose;
import org.starl.sim.apps.AppLoader;
import org.starl.sim.apps.StarlSources;
import org.starl.sim.scenario.Scenario;
import org.starl.sim.scenario.ScenarioLoader;
import org.starl.runtime.trace.TraceWriter;

/**
 * Contact between robots in whole runs of a compiled program whose robots all drive at one
 * point (nothing in it keeps them apart, and the controllers' collision avoidance is off, so
 * that they do push): bodies never overlap by more than 1 mm, at any step, however many push
 * together; walls and obstacles still stop them; a crashed robot is not moved; with
 * {@code robotContact} off they pass through each other. The same crowd with avoidance on,
 * as scenarios ship, never overlaps either.
 */
class RobotContactTest {
    private static final Path CONVERGE = Path.of("src", "test", "resources", "contact", "converge.starl")
            .toAbsolutePath();
    /** The invariant: no two bodies overlap by more than this at the end of any step. */
    private static final double MAX_OVERLAP_MM = 1;
    private static final double CREATE_RADIUS_MM = 165;

    @TempDir
    Path dir;

    /** What a run looked like from outside: every pair of robots at the end of every step, true poses. */
    private static final class Watch implements Simulation.Observer {
        final Scenario scenario;
        double smallestGapMm = Double.POSITIVE_INFINITY;
        int closestRobot = -1;
        int closestOther = -1;
        double closestAtS;
        /** Per pair (a < b), the smallest gap so far, to see that an overlap never deepens. */
        final double[][] gapMm;
        boolean gapWidenedOnly = true;
        /** Every robot's position at the last look. */
        ItemPosition[] last;

        Watch(Scenario scenario) {
            this.scenario = scenario;
            int n = scenario.robots().size();
            gapMm = new double[n][n];
            for (double[] row : gapMm) {
                java.util.Arrays.fill(row, Double.POSITIVE_INFINITY);
            }
        }

        @Override
        public void afterSlice(Simulation simulation) {
            look(simulation);
        }

        void look(Simulation simulation) {
            int n = simulation.robotCount();
            last = new ItemPosition[n];
            for (int i = 0; i < n; i++) {
                last[i] = simulation.pose(i).position();
            }
            for (int a = 0; a < n; a++) {
                for (int b = a + 1; b < n; b++) {
                    double gap = gap(simulation, a, b);
                    if (gap < smallestGapMm) {
                        smallestGapMm = gap;
                        closestRobot = a;
                        closestOther = b;
                        closestAtS = simulation.nowS();
                    }
                    // An overlap (there is one only as placed) may shrink, never deepen.
                    if (gap < 0 && gapMm[a][b] < Double.POSITIVE_INFINITY && gap < gapMm[a][b] - 1e-9) {
                        gapWidenedOnly = false;
                    }
                    if (gap < 0) {
                        gapMm[a][b] = gap;
                    }
                }
            }
        }

        double gap(Simulation simulation, int a, int b) {
            return gap(simulation.pose(a).position(), simulation.pose(b).position(), a, b);
        }

        /** The gap between robots a and b at the given positions. */
        double gap(ItemPosition[] at, int a, int b) {
            return gap(at[a], at[b], a, b);
        }

        private double gap(ItemPosition pa, ItemPosition pb, int a, int b) {
            Scenario.RobotSpec ra = scenario.robots().get(a);
            Scenario.RobotSpec rb = scenario.robots().get(b);
            boolean spatial = ra.parameters().dims() == 3 || rb.parameters().dims() == 3;
            double distance = spatial ? pa.distance(pb) : pa.planarDistance(pb);
            return distance - ra.parameters().radiusMm() - rb.parameters().radiusMm();
        }

        double largestOverlapMm() {
            return Math.max(0, -smallestGapMm);
        }
    }

    private record Run(Simulation.Result result, Watch watch, List<String> trace) {
    }

    private Run run(Path in, String name, long seed, double untilS, String world, String target, String robots,
                    String faults, Simulation.Observer extra, boolean traced) throws Exception {
        return run(in, name, seed, untilS, world, target, robots, faults, extra, traced, false);
    }

    private Run run(Path in, String name, long seed, double untilS, String world, String target, String robots,
                    String faults, Simulation.Observer extra, boolean traced, boolean avoidance) throws Exception {
        world = world.replaceFirst("\\{", "{\"robotAvoidance\": " + avoidance + ", ");
        String json = String.format(Locale.ROOT, """
                {"name": "%s", "app": "%s", "seed": %d, "until": %s, "world": %s,
                 "inputs": {"waypoints": [%s]}, "robots": [%s],
                 "network": {"delayMs": 15, "jitterMs": 5}, "faults": [%s]}""",
                name, CONVERGE.toString().replace("\\", "\\\\"), seed, untilS, world, target, robots, faults);
        Path file = in.resolve(name + "-" + seed + ".json");
        Files.writeString(file, json);
        Scenario scenario = new ScenarioLoader().load(file);
        AppLoader apps = new AppLoader(new StarlSources());
        apps.load(scenario.robots().get(0).app());
        Watch watch = new Watch(scenario);
        Simulation.Observer observer = simulation -> {
            watch.afterSlice(simulation);
            if (extra != null) {
                extra.afterSlice(simulation);
            }
        };
        Path trace = in.resolve(name + "-" + seed + ".jsonl");
        Simulation.Result result;
        try (BufferedWriter out = Files.newBufferedWriter(trace, StandardCharsets.UTF_8);
             TraceWriter writer = traced ? new TraceWriter(out) : null) {
            Simulation simulation = new Simulation(scenario, apps.loaded(), seed, untilS, writer, observer);
            watch.look(simulation);
            result = simulation.run();
        }
        return new Run(result, watch, traced ? Files.readAllLines(trace) : List.of());
    }

    private Run run(String name, long seed, double untilS, String world, String target, String robots, String faults,
                    Simulation.Observer extra) throws Exception {
        return run(dir, name, seed, untilS, world, target, robots, faults, extra, true);
    }

    /** The run's own measure agrees with what the test saw, pair, gap and time. */
    private static void assertMeasureAgrees(Run run) {
        ClosestRobots closest = run.result().closestRobots();
        assertThat(closest).isNotNull();
        assertThat(closest.gapMm()).isCloseTo(run.watch().smallestGapMm, org.assertj.core.data.Offset.offset(1e-9));
        assertThat(List.of(closest.robot(), closest.other(), closest.atS()))
                .isEqualTo(List.of(run.watch().closestRobot, run.watch().closestOther, run.watch().closestAtS));
        assertThat(run.result().largestOverlapMm()).isEqualTo(run.watch().largestOverlapMm());
    }

    /**
     * 64 robots placed at random in a square world of side {@code sideMm} (as densely as the
     * random layout allows), all sent to its centre at {@code altitudeMm}.
     */
    private void crowdNeverOverlaps(String platform, long seed, double sideMm, double altitudeMm) throws Exception {
        crowdNeverOverlaps(platform, seed, sideMm, altitudeMm, false);
    }

    private void crowdNeverOverlaps(String platform, long seed, double sideMm, double altitudeMm, boolean avoidance)
            throws Exception {
        Path in = Files.createTempDirectory("starl-contact");
        String world = String.format(Locale.ROOT, "{\"max\": [%s, %s, 3000]}", sideMm, sideMm);
        ItemPosition centre = new ItemPosition(sideMm / 2, sideMm / 2, altitudeMm);
        String target = String.format(Locale.ROOT, "[%s, %s, %s]", centre.x(), centre.y(), centre.z());
        try {
            Run run = run(in, "crowd-" + platform, seed, 30, world, target,
                    "{\"platform\": \"" + platform + "\", \"count\": 64, \"layout\": \"random\"}", "", null, false,
                    avoidance);
            assertThat(run.watch().largestOverlapMm()).as("the deepest overlap of any two, any step")
                    .isLessThanOrEqualTo(MAX_OVERLAP_MM);
            assertMeasureAgrees(run);
            if (!avoidance) {
                // The crowd did form and push: some two robots were in contact.
                assertThat(run.result().closestRobots().gapMm()).isLessThan(MAX_OVERLAP_MM);
            }
            // Avoidance keeps larger gaps (a drone keeps 150 mm beyond the bodies), so fewer fit near the point.
            assertThat(crowdedNear(run, centre)).as("robots crowding the point at the end")
                    .isGreaterThan(avoidance ? 8 : 16);
        } finally {
            try (Stream<Path> files = Files.walk(in)) {
                for (Path file : files.sorted(Comparator.reverseOrder()).toList()) {
                    Files.delete(file);
                }
            }
        }
    }

    /** How many robots ended within 2 m of the point in the plane (64 Creates fit in a disc of 1.5 m). */
    private static long crowdedNear(Run run, ItemPosition target) {
        return Stream.of(run.watch().last).filter(p -> p.planarDistance(target) < 2000).count();
    }

    @Property(tries = 3, shrinking = ShrinkingMode.OFF)
    void sixtyFourCreatesDrivenAtOnePointNeverOverlap(@ForAll long seed) throws Exception {
        crowdNeverOverlaps("irobot-create", seed, 8000, 0);
    }

    @Property(tries = 3, shrinking = ShrinkingMode.OFF)
    void sixtyFourCreatesDrivenAtOnePointWithAvoidanceOnNeverOverlap(@ForAll long seed) throws Exception {
        crowdNeverOverlaps("irobot-create", seed, 8000, 0, true);
    }

    @Property(tries = 2, shrinking = ShrinkingMode.OFF)
    void sixtyFourDronesFlownAtOnePointNeverOverlap(@ForAll long seed) throws Exception {
        crowdNeverOverlaps("ardrone2", seed, 12000, 1000);
    }

    @Property(tries = 2, shrinking = ShrinkingMode.OFF)
    void sixtyFourDronesFlownAtOnePointWithAvoidanceOnNeverOverlap(@ForAll long seed) throws Exception {
        crowdNeverOverlaps("ardrone2", seed, 12000, 1000, true);
    }

    private static String create(double x, double y) {
        return String.format(Locale.ROOT, "{\"platform\": \"irobot-create\", \"start\": [%s, %s, 0]}", x, y);
    }

    private static final String ROOM = "{\"max\": [4000, 4000, 3000]}";

    private static List<String> contactsOf(Run run, int robot) {
        return run.trace().stream()
                .filter(line -> line.startsWith("{\"ev\":\"contact\"") && line.contains("\"robot\":" + robot + ","))
                .toList();
    }

    @Test
    void twoCreatesDrivenHeadOnStopTouchingWithoutOverlapping() throws Exception {
        Run run = run("head-on", 1, 20, ROOM, "[2000, 2000, 0]", create(800, 2000) + ", " + create(3200, 2000), "", null);
        assertThat(run.watch().largestOverlapMm()).isLessThanOrEqualTo(MAX_OVERLAP_MM);
        assertMeasureAgrees(run);
        // They met at the point and stayed pressed together, within a step of touching, each on its own side.
        assertThat(run.watch().gap(run.watch().last, 0, 1)).isBetween(-MAX_OVERLAP_MM, 10.0);
        assertThat(run.watch().last[0].x()).isLessThan(run.watch().last[1].x());
        assertThat(run.watch().last[0].planarDistance(new ItemPosition(2000, 2000, 0))).isLessThan(2 * CREATE_RADIUS_MM);
        assertThat(contactsOf(run, 0)).first().asString().endsWith("\"with\":\"robot 1\"}");
        assertThat(contactsOf(run, 1)).first().asString().endsWith("\"with\":\"robot 0\"}");
    }

    /**
     * The point lies closer to the wall than a Create's radius: robot 0 drives up against the
     * wall; robot 1 comes in at an angle, pushes into it and slides round it towards the wall.
     * Neither ever enters the wall.
     */
    @Test
    void aRobotPushedAgainstTheWallByAnotherStaysOutOfIt() throws Exception {
        double[] leastX = {Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY};
        Simulation.Observer wall = simulation -> {
            for (int i = 0; i < 2; i++) {
                leastX[i] = Math.min(leastX[i], simulation.pose(i).position().x());
            }
        };
        Run run = run("wall", 2, 30, ROOM, "[120, 2000, 0]", create(700, 2000) + ", " + create(1600, 2700), "", wall);
        assertThat(leastX[0]).as("robot 0, nearest the wall").isGreaterThanOrEqualTo(CREATE_RADIUS_MM);
        assertThat(leastX[1]).as("robot 1").isGreaterThanOrEqualTo(CREATE_RADIUS_MM);
        assertThat(run.watch().largestOverlapMm()).isLessThanOrEqualTo(MAX_OVERLAP_MM);
        assertThat(run.watch().last[0].x()).as("robot 0 got to the wall").isLessThan(CREATE_RADIUS_MM + 60);
        assertThat(run.watch().gap(run.watch().last, 0, 1)).as("robot 1 ends pressed against robot 0").isLessThan(10);
        assertThat(run.trace()).anyMatch(line -> line.startsWith("{\"ev\":\"contact\"") && line.contains("\"with\":\"wall\""));
    }

    @Test
    void aCrashedRobotIsNotMovedByOneDrivingIntoIt() throws Exception {
        Pose[] atCrash = new Pose[1];
        boolean[] movedAfterCrash = {false};
        Simulation.Observer crashed = simulation -> {
            if (simulation.nowS() >= 1.0) {
                Pose now = simulation.pose(0);
                if (atCrash[0] == null) {
                    atCrash[0] = now;
                } else if (!now.equals(atCrash[0])) {
                    movedAfterCrash[0] = true;
                }
            }
        };
        // Robot 0 sits at the point and crashes; robots 1 and 2 drive into it from either side.
        Run run = run("crashed", 3, 20, ROOM, "[2000, 2000, 0]",
                create(2000, 2000) + ", " + create(3400, 2100) + ", " + create(600, 1900),
                "{\"at\": 1.0, \"kind\": \"crash\", \"robot\": 0}", crashed);
        assertThat(movedAfterCrash[0]).as("the crashed robot moved").isFalse();
        assertThat(run.watch().largestOverlapMm()).isLessThanOrEqualTo(MAX_OVERLAP_MM);
        assertThat(run.watch().gap(run.watch().last, 0, 1)).as("robot 1 against the crashed one").isLessThan(10);
        assertThat(run.watch().gap(run.watch().last, 0, 2)).as("robot 2 against the crashed one").isLessThan(10);
        assertThat(contactsOf(run, 1)).first().asString().endsWith("\"with\":\"robot 0\"}");
    }

    @Test
    void withRobotContactOffRobotsPassThroughEachOther() throws Exception {
        Run run = run("ghosts", 4, 20, "{\"max\": [4000, 4000, 3000], \"robotContact\": false}", "[2000, 2000, 0]",
                create(800, 2000) + ", " + create(3200, 2000), "", null);
        // Both reach the point, within q_d (50 mm) of it: their bodies all but coincide.
        assertThat(run.result().largestOverlapMm()).isGreaterThan(2 * CREATE_RADIUS_MM - 2 * 50 - 1);
        assertMeasureAgrees(run);
        assertThat(run.trace()).noneMatch(line -> line.startsWith("{\"ev\":\"contact\""));
    }

    /**
     * The loader keeps Creates apart by two Create radii, so a Create placed near a landed
     * drone (whose radius is larger) overlaps it. The overlap never deepens, and once the
     * Create drives off along the drone, or the drone takes off, the two come apart.
     */
    @Test
    void robotsPlacedOverlappingComeApartAndNeverOverlapMore() throws Exception {
        String drone = "{\"platform\": \"ardrone2\", \"start\": [2000, 2000, 0]}";
        Run run = run("placed", 5, 20, ROOM, "[2400, 3500, 0]", drone + ", " + create(2400, 2000), "", null);
        double placedOverlapMm = 340 + CREATE_RADIUS_MM - 400;
        assertThat(run.result().largestOverlapMm()).as("as placed, and never more").isCloseTo(placedOverlapMm,
                org.assertj.core.data.Offset.offset(1e-9));
        assertThat(run.result().closestRobots().atS()).isZero();
        assertThat(run.watch().gapWidenedOnly).as("the overlap never deepened").isTrue();
        assertThat(run.watch().gap(run.watch().last, 0, 1)).as("apart at the end").isPositive();
    }
}
