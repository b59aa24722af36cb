package org.starl.sweep;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class SweepSmokeTest {
    @TempDir
    Path dir;

    @Test
    void smoke() throws Exception {
        SweepFixture fixture = SweepFixture.wallTour(dir, 60);
        Path file = fixture.sweep("s.json", """
                {"name": "s", "scenarios": ["wall-tour.json"], "seeds": {"from": 1, "to": 2},
                 "axes": [{"network.loss": [0, 0.3]}],
                 "goal": {"ended": "allDone", "variables": {"leg": 4}, "noViolations": ["D1", "D2", "F1", "F2", "A1"]}}
                """);
        Sweep sweep = new SweepLoader().load(file);
        RunExecutor executor = new RunExecutor(sweep);
        for (RunSpec spec : sweep.runs()) {
            RunRow row = executor.run(spec, null);
            System.out.println(row.values());
        }
        assertThat(sweep.runs()).hasSize(4);
    }
}
