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
        CompilationResult compiled = new StarlCompiler().compile(new SourceFile("names.starl", """
                class: Int = 7
                List: String = "l"
                mode: enum{new, idle} = new
                x_: Float = 1.5

                go()
                    pre class == 7
                    eff class = 8
                        mode = idle
                """), d -> { });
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
        assertThat(seen[0].locals()).containsExactly(Map.entry("class", "8"), Map.entry("List", "l"),
                Map.entry("mode", "idle"), Map.entry("x_", "1.5"));
    }
}
