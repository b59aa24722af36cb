package org.starl.cli;

import java.io.PrintWriter;
import java.io.StringWriter;
import picocli.CommandLine;

/** One run of the {@code starl} command in this JVM: its exit code and what it printed. */
record CliRun(int exitCode, String out, String err) {

    /** Runs {@code starl args...} as the launcher would. */
    static CliRun of(String... args) {
        return on(StarlCommand.newCommandLine(), args);
    }

    /** Runs {@code args} on a command line built by the test (e.g. with a stand-in compiler). */
    static CliRun on(CommandLine commandLine, String... args) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        commandLine.setOut(new PrintWriter(out, true));
        commandLine.setErr(new PrintWriter(err, true));
        int exitCode = commandLine.execute(args);
        return new CliRun(exitCode, out.toString(), err.toString());
    }
}
