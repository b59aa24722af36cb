package org.starl.sim.engine;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.BufferedWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.starl.runtime.dsm.SwVariable;
import org.starl.runtime.dsm.ValueType;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.program.AppContext;
import org.starl.runtime.program.Block;
import org.starl.runtime.program.ProgramFactory;
import org.starl.runtime.program.StarlProgram;
import org.starl.sim.scenario.Scenario;
import org.starl.sim.scenario.ScenarioLoader;
import org.starl.runtime.trace.TraceWriter;

/** A program that breaks the single-writer rule while its robot drives: the robot stops safely. */
class ProgramErrorTest {
    @TempDir
    Path dir;

    /** Starts a long drive, then two seconds later writes robot 1's slot. */
    public static final class Trespasser extends StarlProgram {
        private final SwVariable<Long> slot;
        private int phase;

        public Trespasser(AppContext ctx) {
            super(ctx);
            slot = ctx.shared().singleWriter("slot", ValueType.INT, 0L);
        }

        @Override
        public String name() {
            return "trespasser";
        }

        @Override
        public List<Block> blocks() {
            return List.of(
                    Block.of("drive", () -> phase == 0, () -> {
                        ctx.doReachAvoid(ItemPosition.of(4500, 2500));
                        phase = 1;
                    }),
                    Block.of("trespass", () -> phase == 1 && ctx.getTime() > 2, () -> slot.set(1, 5L)));
        }
    }

    @Test
    void aRunTimeErrorStopsTheProgramAndTheRobot() throws Exception {
        Files.writeString(dir.resolve("app.jar"), "stands for a compiled program");
        Path file = dir.resolve("s.json");
        Files.writeString(file, "{\"app\": \"app.jar\", \"until\": 10, \"robots\": ["
                + "{\"platform\": \"test-unicycle\", \"start\": [500, 500]},"
                + "{\"platform\": \"test-unicycle\", \"start\": [4500, 500]}]}");
        Scenario scenario = new ScenarioLoader().load(file);
        Map<Path, ProgramFactory> apps = Map.of(dir.resolve("app.jar").toAbsolutePath().normalize(), Trespasser::new);
        Path trace = dir.resolve("t.jsonl");
        Simulation.Result result;
        try (BufferedWriter out = Files.newBufferedWriter(trace, StandardCharsets.UTF_8);
             TraceWriter writer = new TraceWriter(out)) {
            result = new Simulation(scenario, apps, 1, 10, writer, null).run();
        }
        RobotSummary robot = result.robots().get(0);
        assertThat(robot.stopReason()).isEqualTo("program 'trespasser' stopped: run-time error in block 'trespass': "
                + "robot 0 cannot write slot[1]: a sharedsw slot is written only by its owner, so this robot may write "
                + "slot[0] alone");
        List<String> lines = Files.readAllLines(trace);
        assertThat(lines).anyMatch(line -> line.startsWith("{\"ev\":\"stopped\"") && line.contains("\"robot\":0,"));
        // It drove for about two seconds at most 400 mm/s, then stood still: no motion continued blindly.
        assertThat(robot.travelledMm()).isLessThan(2.3 * 400);
        assertThat(lines).anyMatch(line -> line.startsWith("{\"ev\":\"flags\"") && line.contains("\"robot\":0,")
                && line.contains("\"active\":false"));
    }
}
