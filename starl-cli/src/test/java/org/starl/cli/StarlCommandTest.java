package org.starl.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.PrintWriter;
import java.io.StringWriter;
import org.junit.jupiter.api.Test;
import picocli.CommandLine;

class StarlCommandTest {

    private record Run(int exitCode, String out, String err) {}

    private static Run run(String... args) {
        CommandLine commandLine = StarlCommand.newCommandLine();
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        commandLine.setOut(new PrintWriter(out, true));
        commandLine.setErr(new PrintWriter(err, true));
        int exitCode = commandLine.execute(args);
        return new Run(exitCode, out.toString(), err.toString());
    }

    @Test
    void helpDescribesTheCommand() {
        Run run = run("--help");
        assertThat(run.exitCode()).isZero();
        assertThat(run.out()).contains("Usage: starl").contains("--version");
    }

    @Test
    void versionNamesTheBuiltVersion() {
        Run run = run("--version");
        assertThat(run.exitCode()).isZero();
        assertThat(run.out()).startsWith("starl ").doesNotContain("unknown").doesNotContain("${");
    }

    @Test
    void unknownOptionIsAUsageError() {
        Run run = run("--no-such-option");
        assertThat(run.exitCode()).isEqualTo(64);
        assertThat(run.err()).contains("--no-such-option");
    }
}
