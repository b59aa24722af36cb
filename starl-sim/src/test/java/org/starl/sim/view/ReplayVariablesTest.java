package org.starl.sim.view;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.starl.sim.trace.RecordedRun;

/** The replay shows a robot's recorded variables as they were at the replay's time. */
class ReplayVariablesTest {
    static final String TRACE = """
            {"ev":"meta","format":"starl-trace/1","scenario":"vars","seed":1,"robots":[{"id":0,"platform":"irobot-create","qdMm":50,"dtS":1,"radiusMm":165,"dims":2},{"id":1,"platform":"irobot-create","qdMm":50,"dtS":1,"radiusMm":165,"dims":2}]}
            {"ev":"pos","t":0,"robot":0,"x":500,"y":500,"z":0,"yaw":0}
            {"ev":"var","t":0,"robot":0,"name":"loc","value":"init"}
            {"ev":"var","t":0,"robot":0,"name":"leg","value":0}
            {"ev":"var","t":0,"robot":1,"name":"loc","value":"init"}
            {"ev":"var","t":1,"robot":0,"name":"loc","value":"go"}
            {"ev":"var","t":2,"robot":0,"name":"leg","value":1}
            {"ev":"var","t":2,"robot":0,"name":"goal","value":{"x":1000,"y":500,"z":0}}
            {"ev":"end","t":3,"reason":"until"}
            """;

    @TempDir
    Path dir;

    @Test
    void eachRecordedVariableShowsItsLastValueAtOrBeforeTheTime() throws Exception {
        Path file = Files.writeString(dir.resolve("vars.jsonl"), TRACE);
        RecordedRun run = RecordedRun.read(file);
        assertThat(run.robots().get(0).variables()).hasSize(5);
        Map<String, String> atHalf = ReplayRun.frameAt(run, 0.5, "replay").robots().get(0).variables();
        assertThat(atHalf).containsEntry("var loc", "init").containsEntry("var leg", "0").doesNotContainKey("var goal");
        Map<String, String> atTwo = ReplayRun.frameAt(run, 2, "replay").robots().get(0).variables();
        assertThat(atTwo).containsEntry("var loc", "go").containsEntry("var leg", "1")
                .containsEntry("var goal", "{\"x\":1000,\"y\":500,\"z\":0}");
        assertThat(ReplayRun.frameAt(run, 2, "replay").robots().get(1).variables()).containsEntry("var loc", "init")
                .doesNotContainKey("var leg");
    }
}
