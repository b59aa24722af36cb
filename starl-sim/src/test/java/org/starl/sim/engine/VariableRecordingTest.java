package org.starl.sim.engine;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.starl.lang.CompilationResult;
import org.starl.lang.StarlCompiler;
import org.starl.lang.diag.SourceFile;
import org.starl.runtime.program.ProgramFactory;
import org.starl.runtime.trace.TraceWriter;
import org.starl.sim.scenario.Scenario;
import org.starl.sim.scenario.ScenarioLoader;

/**
 * Recorded variables: the trace has each one's value at time 0, then after each block's effect
 * that changed it, under its StarL name whatever Java calls its field; a name that is not a
 * variable of the program, or is a shared one, is refused with the program's variables.
 */
class VariableRecordingTest {
    private static final ObjectMapper JSON = new ObjectMapper();
    /** Counts to 3 in steps, one a block; its other variables change once or never. */
    private static final String COUNTER = """
            n: Int = 0
            speed: Float = 0.5
            busy: Bool = false
            class: enum{new, idle, over} = new
            seen: Int[]
            sharedmw total: Int = 0

            step()
                pre n < 3
                eff n = n + 1
                    busy = true
                    seen.add(n)
                    if n == 3 then class = over else class = idle

            rest()
                pre n == 3 && busy
                eff busy = false
            """;

    @TempDir
    Path dir;

    @Test
    void theTraceHasTheValuesAtTimeZeroThenEachChangeAfterTheBlockThatMadeIt() throws Exception {
        List<JsonNode> vars = run(COUNTER, "[\"n\", \"busy\", \"class\", \"speed\", \"seen\"]", List.of());
        // At time 0, before the first block, in the order named.
        assertThat(vars.subList(0, 5)).extracting(v -> v.get("name").asText() + "=" + v.get("value"))
                .containsExactly("n=0", "busy=false", "class=\"new\"", "speed=0.5", "seen=[]");
        assertThat(vars.subList(0, 5)).allSatisfy(v -> assertThat(v.get("t").asDouble()).isZero());
        List<String> changes = new ArrayList<>();
        for (JsonNode v : vars.subList(5, vars.size())) {
            changes.add(v.get("name").asText() + "=" + v.get("value"));
        }
        assertThat(changes).containsExactly(
                "n=1", "busy=true", "class=\"idle\"", "seen=[1]",
                "n=2", "seen=[1,2]",
                "n=3", "class=\"over\"", "seen=[1,2,3]",
                "busy=false");
        assertThat(vars).allSatisfy(v -> assertThat(fieldNames(v)).containsExactly("ev", "t", "robot", "name", "value"));
        assertThat(vars).extracting(v -> v.get("name").asText()).doesNotContain("speed_", "class_");
    }

    @Test
    void recordAddsToTheScenariosNamesAndEachVariableIsRecordedOnce() throws Exception {
        List<JsonNode> vars = run(COUNTER, "[\"n\"]", List.of("busy", "n"));
        assertThat(vars.subList(0, 2)).extracting(v -> v.get("name").asText()).containsExactly("n", "busy");
        assertThat(vars).filteredOn(v -> v.get("name").asText().equals("n")).hasSize(4);
    }

    @Test
    void aNameThatIsNoVariableIsRefusedWithTheProgramsVariables() throws Exception {
        assertThatThrownBy(() -> run(COUNTER, "[]", List.of("count")))
                .isInstanceOf(UnknownVariableException.class)
                .hasMessage("'count' is not a variable of the program; counter.jar has n, speed, busy, class, seen");
        assertThatThrownBy(() -> run(COUNTER, "[\"total\"]", List.of()))
                .isInstanceOf(UnknownVariableException.class)
                .hasMessageStartingWith("'total' is a shared variable, whose changes the trace has as shared events "
                        + "already; counter.jar has n, speed");
    }

    private static List<String> fieldNames(JsonNode node) {
        List<String> names = new ArrayList<>();
        node.fieldNames().forEachRemaining(names::add);
        return names;
    }

    /** The var events of 2 s of {@code source} on one robot, recording the scenario's {@code record} and then {@code more}. */
    private List<JsonNode> run(String source, String record, List<String> more) throws Exception {
        CompilationResult compiled = new StarlCompiler().compile(new SourceFile("counter.starl", source), d -> { });
        assertThat(compiled.succeeded()).as(compiled.diagnostics().toString()).isTrue();
        ProgramFactory program = ProgramFactory.ofClass(compiled.loadProgram(getClass().getClassLoader()));
        Files.writeString(dir.resolve("counter.jar"), "stands for the compiled program");
        Path file = dir.resolve("counter.json");
        Files.writeString(file, """
                {"name": "counter", "app": "counter.jar", "seed": 1, "until": 2, "record": %s,
                 "world": {"min": [0, 0, 0], "max": [3000, 3000, 3000]},
                 "robots": [{"platform": "test-unicycle", "start": [1000, 500]}]}""".formatted(record));
        Scenario scenario = new ScenarioLoader().load(file);
        StringWriter text = new StringWriter();
        try (TraceWriter trace = new TraceWriter(text)) {
            Simulation simulation = new Simulation(scenario,
                    Map.of(dir.resolve("counter.jar").toAbsolutePath().normalize(), program), 1, 2, trace, null);
            simulation.record(more);
            simulation.run();
        }
        List<JsonNode> vars = new ArrayList<>();
        for (String line : text.toString().split("\n")) {
            JsonNode node = JSON.readTree(line);
            if (node.get("ev").asText().equals("var")) {
                vars.add(node);
            }
        }
        return vars;
    }
}
