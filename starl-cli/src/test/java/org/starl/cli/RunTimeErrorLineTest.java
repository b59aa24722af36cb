package org.starl.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * End to end: a program that fails at a known line (giveup-then-error.starl reads past the
 * end of its inputs on its last line, 17) is stopped with a reason that names that line, in
 * {@code starl sim}'s summary and in the trace's {@code stopped} events.
 */
class RunTimeErrorLineTest {
    private static final Path BAD_DAY = Path.of("src/test/resources/schema/bad-day.json").toAbsolutePath();
    private static final String REASON = "run-time error at giveup-then-error.starl:18 in block 'boom': "
            + "index 99 is out of range for getInput() (size 1)";

    @TempDir
    Path dir;

    @Test
    void theSummaryAndTheTraceNameTheLineThatFailed() throws Exception {
        Path trace = dir.resolve("bad-day.jsonl");
        CliRun sim = CliRun.of("sim", BAD_DAY.toString(), "--until", "15", "--trace", trace.toString());
        assertThat(sim.out()).as(sim.err()).contains("program 'giveup-then-error' stopped: " + REASON);
        List<String> stopped = Files.readAllLines(trace).stream()
                .filter(line -> line.startsWith("{\"ev\":\"stopped\"")).toList();
        assertThat(stopped).isNotEmpty().allSatisfy(line -> assertThat(line).contains(REASON));
    }
}
