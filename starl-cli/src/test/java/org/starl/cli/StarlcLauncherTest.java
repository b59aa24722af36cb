package org.starl.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/**
 * bin/starlc is a thin launcher: it runs 'starl compile' with the arguments it was given, and tells
 * the command it was typed as starlc, whose help and messages then say starlc.
 */
class StarlcLauncherTest {

    @TempDir
    Path dir;

    @Test
    void starlcRunsStarlCompileWithItsArguments() throws IOException, InterruptedException {
        Path launcher = Path.of("..", "bin", "starlc");
        assumeTrue(Files.isRegularFile(launcher) && Files.isExecutable(Path.of("/bin/sh")));
        Path bin = Files.createDirectories(dir.resolve("bin"));
        Files.copy(launcher, bin.resolve("starlc"));
        // A stand-in for bin/starl that shows how it was called, so that nothing is built.
        Path starl = Files.writeString(bin.resolve("starl"), "#!/bin/sh\necho \"args: $*\"\necho \"opts: $STARL_JAVA_OPTS\"\necho \"as: $STARL_COMMAND\"\n");
        assertThat(starl.toFile().setExecutable(true)).isTrue();
        Process process = new ProcessBuilder("/bin/sh", bin.resolve("starlc").toString(), "app.starl", "-o", "a b.jar")
                .redirectErrorStream(true).start();
        assertThat(process.waitFor(30, TimeUnit.SECONDS)).isTrue();
        String out = new String(process.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertThat(process.exitValue()).as(out).isZero();
        assertThat(out).contains("args: compile app.starl -o a b.jar").contains("opts: -XX:TieredStopAtLevel=1")
                .contains("as: starlc");
    }

    @Test
    void typedAsStarlcTheHelpAndTheMessagesSayStarlc() {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        CommandLine starlc = StarlCommand.starlcCommandLine();
        starlc.setOut(new PrintWriter(out, true));
        starlc.setErr(new PrintWriter(err, true));
        assertThat(starlc.execute("--help")).isZero();
        assertThat(out.toString()).startsWith("Usage: starlc [-hV]").doesNotContain("starl compile")
                .contains("  starlc apps/patrol/patrol.starl").contains("Exit codes:");
        assertThat(starlc.execute(dir.resolve("none.starl").toString())).isEqualTo(66);
        assertThat(err.toString()).isEqualTo("starlc: " + dir.resolve("none.starl") + ": no such file\n");
        // Typed as starl, the same arguments are starl compile's.
        assertThat(CliRun.of("compile", "--help").out()).startsWith("Usage: starl compile [-hV]");
    }

    @Test
    void theLaunchersChoiceOfNameReachesTheCommand() throws IOException, InterruptedException {
        Path java = Path.of(System.getProperty("java.home"), "bin", "java");
        ProcessBuilder builder = new ProcessBuilder(java.toString(), "-cp", System.getProperty("java.class.path"),
                StarlCommand.class.getName(), "compile", "--help").redirectErrorStream(true);
        builder.environment().put(StarlCommand.COMMAND_NAME_ENV, StarlCommand.STARLC);
        Process process = builder.start();
        String out = new String(process.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertThat(process.waitFor(60, TimeUnit.SECONDS)).isTrue();
        assertThat(process.exitValue()).as(out).isZero();
        assertThat(out).startsWith("Usage: starlc ");
    }
}
