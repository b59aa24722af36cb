package org.starl.sim.engine;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.BufferedWriter;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.starl.runtime.program.ProgramFactory;
import org.starl.sim.check.TraceAssertions;
import org.starl.sim.scenario.Scenario;
import org.starl.sim.scenario.ScenarioLoader;
import org.starl.runtime.trace.TraceWriter;

class SimulationTest {
    @TempDir
    Path dir;

    private static final String TOUR = """
            {"name": "wall-tour", "app": "tour.jar", "seed": %d, "until": %s,
             "world": {"min": [0, 0, 0], "max": [5000, 3000, 3000],
                       "obstacles": [{"type": "box", "min": [2300, 0, 0], "max": [2700, 2000, 3000]}]},
             "inputs": {"waypoints": [[1000, 1000], [4000, 1000], [4000, 2500], [1000, 2500]]},
             "robots": [%s],
             "network": {"delayMs": 15, "jitterMs": 5, "loss": %s},
             "faults": [%s],
             "stopWhen": "%s"}""";

    private Scenario scenario(long seed, double until, String robots, double loss, String faults, String stopWhen)
            throws Exception {
        Files.writeString(dir.resolve("tour.jar"), "stands for a compiled program");
        Path file = dir.resolve("scenario-" + seed + ".json");
        Files.writeString(file, String.format(TOUR, seed, until, robots, loss, faults, stopWhen));
        return new ScenarioLoader().load(file);
    }

    private Simulation.Result run(Scenario scenario, Path trace) throws IOException {
        Map<Path, ProgramFactory> apps = Map.of(dir.resolve("tour.jar").toAbsolutePath().normalize(), TourProgram::new);
        try (BufferedWriter out = Files.newBufferedWriter(trace, StandardCharsets.UTF_8);
             TraceWriter writer = new TraceWriter(out)) {
            return new Simulation(scenario, apps, scenario.seed(), scenario.untilS(), writer, null).run();
        }
    }

    private static final String ONE_ROBOT = "{\"platform\": \"test-unicycle\", \"start\": [1000, 500]}";
    private static final String THREE_ROBOTS = ONE_ROBOT
            + ", {\"platform\": \"test-unicycle\", \"start\": [600, 2600]}"
            + ", {\"platform\": \"test-double-integrator\", \"start\": [4500, 500]}";

    @Test
    void theSameScenarioAndSeedGiveTheSameBytesAndAnotherSeedDiffers() throws Exception {
        Path first = dir.resolve("first.jsonl");
        Path second = dir.resolve("second.jsonl");
        Path third = dir.resolve("third.jsonl");
        run(scenario(7, 20, THREE_ROBOTS, 0.1, "", "time"), first);
        run(scenario(7, 20, THREE_ROBOTS, 0.1, "", "time"), second);
        run(scenario(8, 20, THREE_ROBOTS, 0.1, "", "time"), third);
        assertThat(Files.readAllBytes(second)).isEqualTo(Files.readAllBytes(first));
        assertThat(Files.readAllBytes(third)).isNotEqualTo(Files.readAllBytes(first));
        assertThat(Files.size(first)).isGreaterThan(10_000);
    }

    @Test
    void aRobotToursTheWallAndTheTraceMeetsTheSemantics() throws Exception {
        Path trace = dir.resolve("tour.jsonl");
        Simulation.Result result = run(scenario(1, 120, ONE_ROBOT, 0, "", "allDone"), trace);
        assertThat(result.reason()).isEqualTo(Simulation.EndReason.ALL_DONE);
        assertThat(result.robots().get(0).done()).isEqualTo(4);
        assertThat(result.robots().get(0).calls()).isEqualTo(4);
        // Around the wall: start to A 500 mm, A to B about 4,000 around the wall, then 1,500 and 3,000, less q_d at each stop.
        assertThat(result.robots().get(0).travelledMm()).isGreaterThan(8_700);
        TraceAssertions.assertSemantics(trace);
        List<String> lines = Files.readAllLines(trace);
        assertThat(lines.get(0)).startsWith("{\"ev\":\"meta\",\"format\":\"starl-trace/1\",\"scenario\":\"wall-tour\"");
        assertThat(lines.get(lines.size() - 1)).startsWith("{\"ev\":\"end\"").endsWith("\"reason\":\"allDone\"}");
        assertThat(lines).anyMatch(line -> line.contains("\"ev\":\"log\"") && line.contains("leg 4 done"));
    }

    @Test
    void aCrashedRobotStopsSendingAndMoving() throws Exception {
        Path trace = dir.resolve("crash.jsonl");
        Simulation.Result result = run(scenario(2, 20, THREE_ROBOTS, 0, "{\"at\": 3.0, \"kind\": \"crash\", \"robot\": 0}",
                "time"), trace);
        List<String> lines = Files.readAllLines(trace);
        assertThat(lines).contains("{\"ev\":\"fault\",\"t\":3,\"kind\":\"crash\",\"robot\":0}");
        int crashLine = lines.indexOf("{\"ev\":\"fault\",\"t\":3,\"kind\":\"crash\",\"robot\":0}");
        assertThat(lines.subList(crashLine + 1, lines.size()))
                .noneMatch(line -> line.contains("\"robot\":0,") && !line.contains("\"ev\":\"contact\""));
        assertThat(result.robots().get(0).crashed()).isTrue();
        // Robot 0 toured for 3 s and then stood still (an obstacle now); the others went on.
        assertThat(result.robots().get(0).travelledMm()).isLessThan(3 * 400 + 1);
        assertThat(result.robots().get(1).travelledMm()).isGreaterThan(1000);
        assertThat(result.robots().get(2).travelledMm()).isGreaterThan(3000);
        assertThat(lines.subList(crashLine + 1, lines.size()))
                .anyMatch(line -> line.startsWith("{\"ev\":\"pos\"") && line.contains("\"robot\":2,"));
    }

    @Test
    void aPartitionDropsExactlyTheMessagesBetweenItsGroups() throws Exception {
        Path trace = dir.resolve("partition.jsonl");
        run(scenario(3, 16, THREE_ROBOTS, 0,
                "{\"at\": 4.0, \"until\": 12.0, \"kind\": \"partition\", \"groups\": [[0, 1], [2]]}", "time"), trace);
        List<String> lines = Files.readAllLines(trace);
        assertThat(lines).contains("{\"ev\":\"fault\",\"t\":4,\"kind\":\"partition\",\"groups\":[[0,1],[2]]}",
                "{\"ev\":\"fault\",\"t\":12,\"kind\":\"heal\",\"groups\":[[0,1],[2]]}");
        // Robot 1 finishes a leg during the partition: robot 0 learns of it then, robot 2 only once it heals.
        assertThat(sharedUpdates(lines, 1, 1, 4.05, 12.0)).as("robot 1 wrote during the partition").isPositive();
        assertThat(sharedUpdates(lines, 0, 1, 4.05, 12.0)).isPositive();
        assertThat(sharedUpdates(lines, 0, 2, 4.05, 12.0)).isZero();
        assertThat(sharedUpdates(lines, 2, 0, 4.05, 12.0) + sharedUpdates(lines, 2, 1, 4.05, 12.0)).isZero();
        assertThat(sharedUpdates(lines, 2, 1, 12.0, 16.0)).as("robot 2 learns it after the heal").isPositive();
    }

    /** Count of changes of {@code legs[owner]} seen at robot {@code at} in (from, to]. */
    private static long sharedUpdates(List<String> lines, int at, int owner, double from, double to) {
        return lines.stream()
                .filter(line -> line.startsWith("{\"ev\":\"shared\""))
                .filter(line -> line.contains("\"robot\":" + at + ",") && line.contains("\"owner\":" + owner + ","))
                .mapToDouble(line -> Double.parseDouble(line.replaceAll(".*\"t\":([0-9.]+),.*", "$1")))
                .filter(t -> t > from && t <= to)
                .count();
    }

    @Test
    void anInterruptedRunEndsItsTraceWithACompleteLine() throws Exception {
        Scenario scenario = scenario(4, 60, ONE_ROBOT, 0, "", "time");
        Map<Path, ProgramFactory> apps = Map.of(dir.resolve("tour.jar").toAbsolutePath().normalize(), TourProgram::new);
        Path trace = dir.resolve("interrupted.jsonl");
        Simulation.Result result;
        try (BufferedWriter out = Files.newBufferedWriter(trace, StandardCharsets.UTF_8);
             TraceWriter writer = new TraceWriter(out)) {
            Simulation.Observer ctrlC = simulation -> {
                if (simulation.nowS() >= 5) {
                    simulation.interrupt();
                }
            };
            result = new Simulation(scenario, apps, 4, 60, writer, ctrlC).run();
        }
        assertThat(result.reason()).isEqualTo(Simulation.EndReason.INTERRUPTED);
        assertThat(result.endS()).isEqualTo(5.0);
        List<String> lines = Files.readAllLines(trace);
        assertThat(lines.get(lines.size() - 1)).isEqualTo("{\"ev\":\"end\",\"t\":5,\"reason\":\"interrupted\"}");
        TraceAssertions.assertSemantics(trace);
    }

    @Test
    void aViewerSeesTheRobotsAndItsRadioSwitchDropsTraffic() throws Exception {
        Scenario scenario = scenario(3, 5, THREE_ROBOTS, 0, "", "time");
        Map<Path, ProgramFactory> apps = Map.of(dir.resolve("tour.jar").toAbsolutePath().normalize(), TourProgram::new);
        Simulation.Result normal = new Simulation(scenario, apps, 3, 5, null, null).run();
        assertThat(normal.messagesLost()).isZero();
        RobotState[] seen = new RobotState[1];
        Simulation.Observer viewer = run -> {
            if (run.nowS() < 0.015) {
                run.setRadio(1, false);
            }
            seen[0] = run.robotState(1);
        };
        Simulation.Result silent = new Simulation(scenario, apps, 3, 5, null, viewer).run();
        assertThat(silent.messagesLost()).as("robot 1's traffic is dropped").isPositive();
        assertThat(seen[0].radioOn()).isFalse();
        assertThat(seen[0].platform()).isEqualTo("test-unicycle");
        assertThat(seen[0].pose().position().x()).isPositive();
        assertThat(seen[0].locals()).isNotEmpty();
    }
}
