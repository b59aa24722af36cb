package org.starl.sim.engine;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.BufferedWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.starl.lang.StarlCompiler;
import org.starl.lang.diag.SourceFile;
import org.starl.runtime.trace.TraceWriter;
import org.starl.sim.apps.AppLoader;
import org.starl.sim.apps.StarlSources;
import org.starl.sim.scenario.Scenario;
import org.starl.sim.scenario.ScenarioLoader;

/**
 * A run-time error names the StarL line that failed, in the robot's stop reason and in the
 * trace's {@code stopped} event: in a function called from a block, and in an effect so large
 * that it runs in parts of a class of its own.
 */
class RunTimeErrorLineTest {
    @TempDir
    Path dir;

    @Test
    void anErrorInAFunctionNamesTheFunctionsLine() throws Exception {
        String reason = stopReasonOf("pick.starl", """
                // Fails inside a function called from a block.
                n: Int = 0
                xs: Int[]

                fun pick(i: Int): Int
                    log("picking " + i)
                    return xs[i]
                end

                start()
                    pre n == 0
                    eff xs.add(1)
                        n = pick(5)
                """);
        assertThat(reason).isEqualTo("program 'pick' stopped: run-time error at pick.starl:7 in block 'start': "
                + "index 5 is out of range for xs (size 1)");
    }

    @Test
    void anErrorInAGuardNamesTheGuardsLine() throws Exception {
        String reason = stopReasonOf("guard.starl", """
                xs: Int[]

                go()
                    pre xs.size() == 0 &&
                        xs[2] > 0
                    eff xs.add(1)
                """);
        assertThat(reason).isEqualTo("program 'guard' stopped: run-time error at guard.starl:4 in block 'go': "
                + "index 2 is out of range for xs (size 0)");
    }

    @Test
    void anErrorLateInAnEffectRunInPartsNamesItsLine() throws Exception {
        StringBuilder program = new StringBuilder("n: Int = 0\nxs: Int[]\n\nbig()\n    pre n == 0\n    eff n = 1\n");
        int statements = 4_000;
        for (int i = 0; i < statements; i++) {
            program.append("        n = n + ").append(i % 7).append('\n');
        }
        program.append("        for i = 1 to 3\n            n = n / (3 - i)\n        end\n");
        int failing = 6 + statements + 2;
        String java = new StarlCompiler().generateJava(new SourceFile("big.starl", program.toString()), d -> { })
                .java().orElseThrow().source();
        assertThat(java).as("the effect runs in parts of a class of its own").contains("class BigEffect")
                .contains("void part2()");
        String reason = stopReasonOf("big.starl", program.toString());
        assertThat(reason).isEqualTo("program 'big' stopped: run-time error at big.starl:" + failing
                + " in block 'big': integer division by zero");
    }

    /** Runs {@code source} on one robot for two simulated seconds; its stop reason, which the trace must agree with. */
    private String stopReasonOf(String fileName, String source) throws Exception {
        Path app = dir.resolve(fileName);
        Files.writeString(app, source);
        Path file = dir.resolve("scenario.json");
        Files.writeString(file, """
                {"name": "line", "app": "%s", "seed": 1, "until": 2,
                 "world": {"min": [0, 0, 0], "max": [3000, 3000, 3000]},
                 "robots": [{"platform": "test-unicycle", "start": [1000, 500]}]}""".formatted(fileName));
        Scenario scenario = new ScenarioLoader().load(file);
        AppLoader apps = new AppLoader(new StarlSources());
        apps.load(scenario.robots().get(0).app());
        Path trace = dir.resolve("line.jsonl");
        Simulation.Result result;
        try (BufferedWriter out = Files.newBufferedWriter(trace, StandardCharsets.UTF_8);
             TraceWriter writer = new TraceWriter(out)) {
            result = new Simulation(scenario, apps.loaded(), 1, 2, writer, null).run();
        }
        String reason = result.robots().get(0).stopReason();
        List<String> stopped = Files.readAllLines(trace).stream().filter(l -> l.startsWith("{\"ev\":\"stopped\"")).toList();
        assertThat(stopped).hasSize(1);
        assertThat(stopped.get(0)).contains("\"reason\":\"" + reason + "\"");
        return reason;
    }
}
