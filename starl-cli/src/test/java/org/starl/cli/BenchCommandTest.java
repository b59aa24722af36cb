package org.starl.cli;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

class BenchCommandTest {

    @Test
    void roundsOutsideOneToFiftyAreAUsageErrorAndRunNothing() {
        for (String rounds : new String[] {"0", "-3", "51"}) {
            CliRun run = CliRun.of("bench", "race", "--rounds", rounds);
            assertThat(run.exitCode()).as(rounds).isEqualTo(64);
            assertThat(run.err()).isEqualTo("starl bench: --rounds must be between 1 and 50, not " + rounds
                    + System.lineSeparator());
            assertThat(run.out()).isEmpty();
        }
    }

    @Test
    void roundsThatAreNoNumberAreAUsageErrorNamingTheOption() {
        CliRun run = CliRun.of("bench", "race", "--rounds", "many");
        assertThat(run.exitCode()).isEqualTo(64);
        assertThat(run.err()).contains("--rounds").contains("many");
    }

    @Test
    void aBenchmarkThatCannotRunHereSaysWhyWithoutAStackTraceAndTheExitCodeTellsIt() {
        // In the tests the benchmarks run from the classes directories, not from a checkout's starl.jar.
        CliRun run = CliRun.of("bench", "compile-cold");
        assertThat(run.exitCode()).isEqualTo(69);
        assertThat(run.out()).startsWith("compile-cold — ");
        assertThat(run.err()).startsWith("starl bench: compile-cold cannot run here: it times bin/starl")
                .doesNotContain("internal error").doesNotContain("\tat ").doesNotContain("Exception");
    }

    @Test
    void theListNamesTheSimulatorsBenchmarks() {
        CliRun run = CliRun.of("bench", "--list", "--rounds", "3");
        assertThat(run.exitCode()).isZero();
        assertThat(run.out()).contains("race — ").contains("sim — ");
    }
}
