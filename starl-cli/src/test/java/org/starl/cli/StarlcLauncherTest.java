package org.starl.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** bin/starlc is a thin launcher: it runs 'starl compile' with the arguments it was given. */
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
        Path starl = Files.writeString(bin.resolve("starl"), "#!/bin/sh\necho \"args: $*\"\necho \"opts: $STARL_JAVA_OPTS\"\n");
        assertThat(starl.toFile().setExecutable(true)).isTrue();
        Process process = new ProcessBuilder("/bin/sh", bin.resolve("starlc").toString(), "app.starl", "-o", "a b.jar")
                .redirectErrorStream(true).start();
        assertThat(process.waitFor(30, TimeUnit.SECONDS)).isTrue();
        String out = new String(process.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertThat(process.exitValue()).as(out).isZero();
        assertThat(out).contains("args: compile app.starl -o a b.jar").contains("opts: -XX:TieredStopAtLevel=1");
    }
}
