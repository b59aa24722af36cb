package org.starl.sim.apps;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.BufferedWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.RoundObstacle;
import org.starl.runtime.trace.TraceWriter;
import org.starl.sim.check.Trace;
import org.starl.sim.check.TraceAssertions;
import org.starl.sim.engine.Simulation;
import org.starl.sim.scenario.Scenario;
import org.starl.sim.scenario.ScenarioLoader;

/**
 * {@code examples/follow-the-leader.json}: a Create tours four way-points, a Create follows
 * it and a drone follows the second Create at its cruise height of 1 m, each keeping out of
 * the space round the robot ahead that it puts into its unsafe set.
 */
class FollowTheLeaderTest {
    private static final Path EXAMPLE = Path.of("..", "examples", "follow-the-leader.json").toAbsolutePath()
            .normalize();
    /** The app's keepOutMm and gapMm. */
    private static final double KEEP_OUT_MM = 600;
    private static final double GAP_MM = 1200;

    @TempDir
    Path dir;

    @Test
    void theLeaderToursItsWayPointsAndEachFollowerKeepsOutOfTheSpaceRoundTheRobotAhead() throws Exception {
        Scenario scenario = new ScenarioLoader().load(EXAMPLE);
        AppLoader apps = new AppLoader(new StarlSources());
        for (Scenario.RobotSpec robot : scenario.robots()) {
            apps.load(robot.app());
        }
        Path trace = dir.resolve("follow.jsonl");
        Simulation.Result result;
        try (BufferedWriter out = Files.newBufferedWriter(trace, StandardCharsets.UTF_8);
             TraceWriter writer = new TraceWriter(out)) {
            result = new Simulation(scenario, apps.loaded(), scenario.seed(), scenario.untilS(), writer, null).run();
        }
        TraceAssertions.assertSemantics(trace);
        List<String> lines = Files.readAllLines(trace);
        for (int leg = 0; leg < 4; leg++) {
            String reached = "reached way-point " + leg + " at";
            assertThat(lines).as("the leader's log").anyMatch(line -> line.contains(reached));
        }
        assertThat(result.robots()).allSatisfy(robot -> assertThat(robot.stopReason()).isNull());

        Trace read = Trace.read(trace);
        List<Map<Double, ItemPosition>> positions = new ArrayList<>();
        for (Trace.RobotTrace robot : read.robots()) {
            Map<Double, ItemPosition> at = new TreeMap<>();
            for (Trace.Event event : robot.events()) {
                if (event instanceof Trace.Position p) {
                    at.put(p.t(), p.position());
                }
            }
            positions.add(at);
        }
        // Followers put the space round the robot ahead into their unsafe sets: a column round a
        // Create (robot 1 is one, so the drone's calls hold columns).
        List<Trace.Call> droneCalls = calls(read.robots().get(2));
        assertThat(droneCalls).isNotEmpty();
        assertThat(droneCalls.get(droneCalls.size() - 1).unsafe().items())
                .anySatisfy(o -> assertThat(o).isInstanceOfSatisfying(RoundObstacle.class, RoundObstacle::column));
        // The drone cruises at 1 m.
        assertThat(droneCalls).allSatisfy(call -> assertThat(call.target().z()).isEqualTo(1000));

        double[] closest = {Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY};
        for (Map.Entry<Double, ItemPosition> fix : positions.get(1).entrySet()) {
            ItemPosition leader = positions.get(0).get(fix.getKey());
            if (leader != null) {
                closest[1] = Math.min(closest[1], leader.planarDistance(fix.getValue()));
            }
        }
        for (Map.Entry<Double, ItemPosition> fix : positions.get(2).entrySet()) {
            ItemPosition ahead = positions.get(1).get(fix.getKey());
            if (ahead != null) {
                closest[2] = Math.min(closest[2], ahead.planarDistance(fix.getValue()));
            }
        }
        assertThat(closest[1]).as("closest the Create came to the leader").isGreaterThan(KEEP_OUT_MM);
        assertThat(closest[2]).as("closest the drone came, in the plane, to the Create ahead").isGreaterThan(KEEP_OUT_MM);
        // The tour ends where it began its last leg, and the followers are close behind: the team stopped together.
        assertThat(read.endS()).as("allDone before the scenario's until").isLessThan(scenario.untilS());
        assertThat(last(positions.get(0)).planarDistance(ItemPosition.of(1500, 1000))).isLessThan(100);
        assertThat(last(positions.get(1)).planarDistance(last(positions.get(0)))).isBetween(GAP_MM - 100, 2 * GAP_MM);
        assertThat(last(positions.get(2)).planarDistance(last(positions.get(1)))).isBetween(GAP_MM - 200, 2 * GAP_MM);
    }

    private static List<Trace.Call> calls(Trace.RobotTrace robot) {
        List<Trace.Call> calls = new ArrayList<>();
        for (Trace.Event event : robot.events()) {
            if (event instanceof Trace.Call call) {
                calls.add(call);
            }
        }
        return calls;
    }

    private static ItemPosition last(Map<Double, ItemPosition> positions) {
        ItemPosition last = null;
        for (ItemPosition p : positions.values()) {
            last = p;
        }
        return last;
    }
}
