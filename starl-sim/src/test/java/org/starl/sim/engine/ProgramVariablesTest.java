package org.starl.sim.engine;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.starl.lang.CompilationResult;
import org.starl.lang.StarlCompiler;
import org.starl.lang.diag.SourceFile;
import org.starl.runtime.program.ProgramFactory;
import org.starl.sim.scenario.Scenario;
import org.starl.sim.scenario.ScenarioLoader;

/** A viewer sees a program's variables under their StarL names, whatever Java calls their fields. */
class ProgramVariablesTest {
    @TempDir
    Path dir;

    @Test
    void variablesNamedLikeJavaKeywordsAndTypesShowUnderTheirStarlNames() throws Exception {
        RobotState state = runOneSecond("""
                class: Int = 7
                List: String = "l"
                mode: enum{new, idle} = new
                x_: Float = 1.5

                go()
                    pre class == 7
                    eff class = 8
                        mode = idle
                """);
        assertThat(state.locals()).containsExactly(Map.entry("class", "8"), Map.entry("List", "l"),
                Map.entry("mode", "idle"), Map.entry("x_", "1.5"));
    }

    @Test
    void variablesPastThoseTheProgramClassHoldsItselfShowInSourceOrder() throws Exception {
        int n = 20_005;
        StringBuilder program = new StringBuilder();
        for (int i = 0; i < n; i++) {
            program.append('v').append(i).append(": Int = ").append(i).append('\n');
        }
        program.append("\ngo()\n    pre v0 == 0\n    eff v").append(n - 1).append(" = 1\n        v0 = 1\n");
        RobotState state = runOneSecond(program.toString());
        assertThat(state.locals()).hasSize(n).containsEntry("v0", "1").containsEntry("v19999", "19999")
                .containsEntry("v20000", "20000").containsEntry("v" + (n - 1), "1");
        assertThat(state.locals().keySet()).startsWith("v0", "v1").endsWith("v20003", "v20004");
    }

    /** Robot 0's state at the end of one simulated second of {@code source}. */
    private RobotState runOneSecond(String source) throws Exception {
        CompilationResult compiled = new StarlCompiler().compile(new SourceFile("names.starl", source), d -> { });
        assertThat(compiled.succeeded()).isTrue();
        ProgramFactory program = ProgramFactory.ofClass(compiled.loadProgram(getClass().getClassLoader()));
        Files.writeString(dir.resolve("names.jar"), "stands for the compiled program");
        Path file = dir.resolve("names.json");
        Files.writeString(file, """
                {"name": "names", "app": "names.jar", "seed": 1, "until": 1,
                 "world": {"min": [0, 0, 0], "max": [3000, 3000, 3000]},
                 "robots": [{"platform": "test-unicycle", "start": [1000, 500]}]}""");
        Scenario scenario = new ScenarioLoader().load(file);
        RobotState[] seen = new RobotState[1];
        Simulation.Observer viewer = run -> seen[0] = run.robotState(0);
        new Simulation(scenario, Map.of(dir.resolve("names.jar").toAbsolutePath().normalize(), program), 1, 1, null,
                viewer).run();
        return seen[0];
    }
}
