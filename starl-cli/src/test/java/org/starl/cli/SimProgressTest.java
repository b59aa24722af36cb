package org.starl.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.time.Duration;
import java.util.function.Predicate;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.starl.runtime.time.WallClock;

/** What {@code starl sim} says on stderr while it sets up and runs: when, how often, and what. */
class SimProgressTest {
    private final StringWriter text = new StringWriter();
    private final PrintWriter err = new PrintWriter(text, true);
    private final WallClock wall = new WallClock("progress-test", e -> { });

    @AfterEach
    void stop() {
        wall.close();
    }

    /** The output once {@code until} holds of it (within 10 s). */
    private String awaitOutput(Predicate<String> until) {
        return await("the progress output").atMost(Duration.ofSeconds(10)).pollInterval(Duration.ofMillis(5))
                .until(this::output, until);
    }

    private String output() {
        synchronized (text) {
            return text.toString();
        }
    }

    @Test
    void aLongSetUpSaysWhichStepItIsAtThenTheRunItsVirtualTimeAndWhenOneSliceTakesLong() throws Exception {
        SimProgress progress = new SimProgress(err, wall, false, 0, 20_000_000L);
        progress.phase("compiling patrol.starl (1 of 2)");
        assertThat(awaitOutput(s -> s.contains("compiling"))).startsWith("sim: compiling patrol.starl (1 of 2)... ");
        progress.running(2.0, null, 1000);
        assertThat(awaitOutput(s -> s.contains("1,000 robots")))
                .contains("sim:     0.0 / 2.0 s  -  1,000 robots  0 messages\n");
        // No slice has ended for two seconds: the line says for how long the run has been at that time.
        assertThat(awaitOutput(s -> s.contains("(at 0.00 s of virtual time for ")))
                .containsPattern("1,000 robots  0 messages  \\(at 0\\.00 s of virtual time for [2-9] s\\)\n");
        progress.close();
        int length = output().length();
        await("nothing after close").during(Duration.ofMillis(100)).atMost(Duration.ofSeconds(2))
                .until(() -> output().length() == length);
        assertThat(output()).as("nothing after close").hasSize(length);
    }

    @Test
    void aQuickCommandSaysNothing() throws Exception {
        SimProgress progress = new SimProgress(err, wall, false, SimProgress.QUIET_NANOS, 20_000_000L);
        progress.phase("loading s.json");
        progress.running(60, null, 3);
        // The command takes 300 ms, and nothing is said meanwhile.
        await("silence while the command runs").during(Duration.ofMillis(300)).atMost(Duration.ofSeconds(2))
                .until(() -> output().isEmpty());
        progress.close();
        assertThat(text.toString()).isEmpty();
    }

    @Test
    void onATerminalABarIsRedrawnInPlaceAndEndedWithItsLine() throws Exception {
        SimProgress progress = new SimProgress(err, wall, true, 0, 20_000_000L);
        progress.running(10, null, 2);
        assertThat(awaitOutput(s -> s.split("\r").length > 2)).startsWith("\r[..............................]     0.0 / "
                + "10.0 s  -  2 robots  0 messages    \r[").doesNotContain("\n");
        progress.close();
        assertThat(text.toString()).endsWith("    \n");
    }
}
