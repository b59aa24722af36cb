package org.starl.sim.check;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.random.RandomSource;
import org.starl.sim.trace.TraceFormatException;

/** Hand-written traces with gaps known by construction, and a random crowd checked against brute force. */
class RobotGapsTest {
    private static final String CREATES = "{\"ev\":\"meta\",\"format\":\"starl-trace/1\",\"scenario\":\"gaps\",\"seed\":1,"
            + "\"robots\":[{\"id\":0,\"platform\":\"irobot-create\",\"qdMm\":50,\"dtS\":1,\"radiusMm\":150,\"dims\":2},"
            + "{\"id\":1,\"platform\":\"irobot-create\",\"qdMm\":50,\"dtS\":1,\"radiusMm\":150,\"dims\":2}]}";
    private static final String CREATE_AND_DRONE = "{\"ev\":\"meta\",\"format\":\"starl-trace/1\",\"scenario\":\"gaps\","
            + "\"seed\":1,\"robots\":[{\"id\":0,\"platform\":\"irobot-create\",\"qdMm\":50,\"dtS\":1,\"radiusMm\":165,"
            + "\"dims\":2},{\"id\":1,\"platform\":\"ardrone2\",\"qdMm\":150,\"dtS\":1,\"radiusMm\":340,\"dims\":3}]}";
    private static final String DRONES = "{\"ev\":\"meta\",\"format\":\"starl-trace/1\",\"scenario\":\"gaps\",\"seed\":1,"
            + "\"robots\":[{\"id\":0,\"platform\":\"ardrone2\",\"qdMm\":150,\"dtS\":1,\"radiusMm\":340,\"dims\":3},"
            + "{\"id\":1,\"platform\":\"ardrone2\",\"qdMm\":150,\"dtS\":1,\"radiusMm\":340,\"dims\":3}]}";

    @TempDir
    Path dir;

    private Trace read(String header, String... lines) throws IOException, TraceFormatException {
        Path file = dir.resolve("trace.jsonl");
        Files.writeString(file, header + "\n" + String.join("\n", lines) + "\n");
        return Trace.read(file);
    }

    static String pos(double t, int robot, double x, double y, double z) {
        return "{\"ev\":\"pos\",\"t\":" + t + ",\"robot\":" + robot + ",\"x\":" + x + ",\"y\":" + y + ",\"z\":" + z
                + ",\"yaw\":0}";
    }

    static String end(double t) {
        return "{\"ev\":\"end\",\"t\":" + t + ",\"reason\":\"until\"}";
    }

    @Test
    void twoRobotsApproachOverlapByAKnownAmountAndPart() throws Exception {
        // Radii 150 + 150: robot 1 at x = 400 is 100 mm clear of robot 0 at the origin, at 280 it is 20 mm into it.
        Trace trace = read(CREATES, pos(0, 0, 0, 0, 0), pos(0, 1, 400, 0, 0), pos(1, 1, 320, 0, 0),
                pos(2, 1, 290, 0, 0), pos(3, 1, 280, 0, 0), pos(4, 1, 310, 0, 0), end(5));
        GapReport report = RobotGaps.measure(trace);
        assertThat(report.closest()).isEqualTo(new GapReport.Closest(0, 1, -20, 3));
        assertThat(report.overlaps()).containsExactly(new GapReport.Overlap(0, 1, 2, 4, false, 20, 3));
        assertThat(report.deepestOverlapMm()).isEqualTo(20);
        assertThat(report.deeperThan(20)).isEmpty();
        assertThat(report.deeperThan(19.9)).hasSize(1);
        assertThat(report.overlaps().get(0).toString())
                .isEqualTo("robots 0 and 1 from 2.000 s to 4.000 s, deepest 20.000 mm at 3.000 s");
    }

    @Test
    void eachRobotStandsAtItsLatestFixBetweenItsOwnFixes() throws Exception {
        // Robot 0 backs off at 3.5 s, between robot 1's fixes: the overlap ends then, not at robot 1's next fix.
        Trace trace = read(CREATES, pos(0, 0, 0, 0, 0), pos(0, 1, 400, 0, 0), pos(2, 1, 290, 0, 0),
                pos(2.5, 0, -5, 0, 0), pos(3, 1, 280, 0, 0), pos(3.5, 0, -50, 0, 0), pos(4, 1, 310, 0, 0), end(5));
        GapReport report = RobotGaps.measure(trace);
        // At 3 s: robot 0 at -5 (its fix of 2.5 s), robot 1 at 280: 285 - 300 = -15.
        assertThat(report.overlaps()).containsExactly(new GapReport.Overlap(0, 1, 2, 3.5, false, 15, 3));
        assertThat(report.closest()).isEqualTo(new GapReport.Closest(0, 1, -15, 3));
    }

    @Test
    void fixesOfOneMomentAreAppliedTogether() throws Exception {
        // Both move at 1 s, robot 1 listed first: robot 1's new fix is never measured against robot 0's old one.
        Trace trace = read(CREATES, pos(0, 0, 0, 0, 0), pos(0, 1, 400, 0, 0), pos(1, 1, 200, 0, 0),
                pos(1, 0, -200, 0, 0), end(2));
        GapReport report = RobotGaps.measure(trace);
        assertThat(report.overlaps()).isEmpty();
        assertThat(report.closest()).isEqualTo(new GapReport.Closest(0, 1, 100, 0));
    }

    @Test
    void aGroundRobotUnderADroneAtOneMetreDoesNotOverlapIt() throws Exception {
        // The Create's fix says z = 12, but a ground robot is on the floor: 1000 - 165 - 340 = 495 mm.
        Trace trace = read(CREATE_AND_DRONE, pos(0, 0, 1000, 1000, 12), pos(0, 1, 1000, 1000, 1000),
                pos(1, 1, 1000, 1000, 1000), end(2));
        GapReport report = RobotGaps.measure(trace);
        assertThat(report.overlaps()).isEmpty();
        assertThat(report.closest()).isEqualTo(new GapReport.Closest(0, 1, 495, 0));
    }

    @Test
    void aDroneThatLandsBesideAGroundRobotOverlapsItInSpace() throws Exception {
        // 400 mm apart in the plane: at 1 m the gap is sqrt(400² + 1000²) - 505, on the floor 400 - 505 = -105.
        Trace trace = read(CREATE_AND_DRONE, pos(0, 0, 1000, 1000, 0), pos(0, 1, 1400, 1000, 1000),
                pos(1, 1, 1400, 1000, 0), end(2));
        GapReport report = RobotGaps.measure(trace);
        assertThat(report.overlaps()).containsExactly(new GapReport.Overlap(0, 1, 1, 2, true, 105, 1));
    }

    @Test
    void twoDronesOverlapInSpaceAndPassOneAboveTheOther() throws Exception {
        // Radii 340 + 340 = 680. At 1 s: 300 apart in the plane, 400 in height: 500 - 680 = -180.
        // At 2 s: one straight above the other, 1 m up: 1000 - 680 = 320, no overlap though they coincide in the plane.
        Trace trace = read(DRONES, pos(0, 0, 0, 0, 1000), pos(0, 1, 3000, 0, 1000), pos(1, 1, 300, 0, 1400),
                pos(2, 1, 0, 0, 2000), end(3));
        GapReport report = RobotGaps.measure(trace);
        assertThat(report.overlaps()).containsExactly(new GapReport.Overlap(0, 1, 1, 2, false, 180, 1));
        assertThat(report.closest().gapMm()).isCloseTo(-180, within(1e-9));
    }

    @Test
    void aCrashedRobotStaysWhereItWasAndIsRunInto() throws Exception {
        Trace trace = read(CREATES, pos(0, 0, 0, 0, 0), pos(0, 1, 1000, 0, 0), pos(1, 1, 1000, 0, 0),
                "{\"ev\":\"fault\",\"t\":1.2,\"kind\":\"crash\",\"robot\":1}", pos(2, 0, 500, 0, 0),
                pos(3, 0, 750, 0, 0), end(4));
        GapReport report = RobotGaps.measure(trace);
        assertThat(report.overlaps()).containsExactly(new GapReport.Overlap(0, 1, 3, 4, true, 50, 3));
        assertThat(report.overlaps().get(0).toString()).contains("to 4.000 s (the end of the trace)");
    }

    @Test
    void aRobotWithoutFixesIsNotMeasuredAndOneRobotHasNoGap() throws Exception {
        Trace trace = read(CREATES, pos(0, 0, 0, 0, 0), pos(1, 0, 10, 0, 0), end(2));
        GapReport report = RobotGaps.measure(trace);
        assertThat(report.closest()).isNull();
        assertThat(report.overlaps()).isEmpty();
    }

    @Test
    void aHeaderWithoutARadiusIsAnErrorNamingTheLine() throws Exception {
        String header = CREATES.replace(",\"radiusMm\":150", "");
        assertThatThrownBy(() -> read(header, pos(0, 0, 0, 0, 0)))
                .isInstanceOf(TraceFormatException.class).hasMessageEndingWith(":1:76: robots[0]: missing field 'radiusMm'");
    }

    @Test
    void aRandomCrowdOfGroundRobotsAndDronesMatchesBruteForce() {
        // 120 robots in a 6 m x 4 m room, each with fixes at its own times, wandering into each other now and then.
        RandomSource random = RandomSource.seeded(42);
        List<Trace.RobotTrace> robots = new ArrayList<>();
        for (int id = 0; id < 120; id++) {
            boolean aerial = id % 3 == 0;
            double periodS = aerial ? 0.03 : 0.05;
            double phaseS = random.nextInt(5) * 0.01;
            double x = random.nextDouble(0, 6000);
            double y = random.nextDouble(0, 4000);
            double z = aerial ? random.nextDouble(0, 2000) : 0;
            List<Trace.Event> events = new ArrayList<>();
            for (double t = phaseS; t < 10; t += periodS) {
                x = Math.max(0, Math.min(6000, x + random.nextGaussian() * 40));
                y = Math.max(0, Math.min(4000, y + random.nextGaussian() * 40));
                z = aerial ? Math.max(0, Math.min(2500, z + random.nextGaussian() * 20)) : 0;
                events.add(new Trace.Position(Math.round(t * 1e6) / 1e6, new ItemPosition(x, y, z)));
            }
            robots.add(new Trace.RobotTrace(id, aerial ? "ardrone2" : "irobot-create", 50, 1, aerial ? 340 : 165,
                    aerial ? 3 : 2, events));
        }
        Trace trace = new Trace("crowd", robots, 10);
        GapReport fast = RobotGaps.measure(trace);
        GapReport slow = BruteForceGaps.measure(trace);
        assertThat(fast.overlaps()).hasSizeGreaterThan(50);
        assertSame(fast, slow);
    }

    @Test
    void widelySpacedRobotsStillGetTheirExactSmallestGap() {
        // Far apart on a grid: the smallest gap is metres, found without looking at every pair each time.
        RandomSource random = RandomSource.seeded(7);
        List<Trace.RobotTrace> robots = new ArrayList<>();
        for (int id = 0; id < 64; id++) {
            List<Trace.Event> events = new ArrayList<>();
            for (double t = 0; t < 5; t += 0.05) {
                events.add(new Trace.Position(Math.round(t * 1e6) / 1e6, new ItemPosition(
                        (id % 8) * 10_000 + random.nextGaussian() * 200, (id / 8) * 10_000 + random.nextGaussian() * 200,
                        0)));
            }
            robots.add(new Trace.RobotTrace(id, "irobot-create", 50, 1, 165, 2, events));
        }
        Trace trace = new Trace("grid", robots, 5);
        GapReport fast = RobotGaps.measure(trace);
        assertThat(fast.overlaps()).isEmpty();
        assertThat(fast.closest().gapMm()).isGreaterThan(7000);
        assertSame(fast, BruteForceGaps.measure(trace));
    }

    @Test
    void oneWildFixFarAwayNeitherBreaksTheGridNorTheFigures() {
        // Robots in a row, and one fix 300,000 km off (a broken position feed).
        List<Trace.RobotTrace> robots = new ArrayList<>();
        for (int id = 0; id < 3; id++) {
            List<Trace.Event> events = new ArrayList<>();
            for (int k = 0; k < 20; k++) {
                double x = id == 2 && k == 5 ? 3e11 : 1000 + (340 - k) * id;
                events.add(new Trace.Position(k * 0.05, new ItemPosition(x, 0, 0)));
            }
            robots.add(new Trace.RobotTrace(id, "irobot-create", 50, 1, 165, 2, events));
        }
        Trace trace = new Trace("wild", robots, 1);
        GapReport fast = RobotGaps.measure(trace);
        assertThat(fast.closest().gapMm()).isEqualTo(-9);
        assertThat(fast.overlaps()).isNotEmpty();
        assertSame(fast, BruteForceGaps.measure(trace));
    }

    @Test
    void theGridHasAboutOneRobotPerCellAndNeverBillionsOfCells() {
        // Three Creates in the race's 6 m x 4 m: cells of sqrt(24 m² / 3).
        assertThat(RobotGaps.cellSizeMm(6000, 4000, 3, 165)).isCloseTo(Math.sqrt(8e6), within(1e-6));
        // Crowded: never smaller than two radii, so that an overlap is always in a neighbouring cell.
        assertThat(RobotGaps.cellSizeMm(6000, 4000, 1000, 340)).isEqualTo(680);
        // In a row, 300,000 km long: two radii would be 900 million cells.
        double cellMm = RobotGaps.cellSizeMm(3e11, 0, 3, 165);
        assertThat(RobotGaps.cells(3e11, 0, 330)).isGreaterThan(1e9);
        assertThat(RobotGaps.cells(3e11, 0, cellMm)).isLessThanOrEqualTo(RobotGaps.cellLimit(3)).isGreaterThan(500);
    }

    /** The same report; on a difference, the first overlap that differs rather than two long lists. */
    private static void assertSame(GapReport fast, GapReport slow) {
        assertThat(fast.closest()).isEqualTo(slow.closest());
        for (int i = 0; i < Math.min(fast.overlaps().size(), slow.overlaps().size()); i++) {
            GapReport.Overlap f = fast.overlaps().get(i);
            GapReport.Overlap o = slow.overlaps().get(i);
            assertThat(List.of(f.robotA(), f.robotB(), f.startS(), f.endS(), f.open(), f.depthMm(), f.deepestS()))
                    .as("overlap %d of %d", i, slow.overlaps().size())
                    .isEqualTo(List.of(o.robotA(), o.robotB(), o.startS(), o.endS(), o.open(), o.depthMm(), o.deepestS()));
        }
        assertThat(fast.overlaps()).hasSameSizeAs(slow.overlaps());
    }
}
