package org.starl.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code starl compile ...} runs on a command line with the compile command alone
 * ({@link StarlCommand#compileCommandLine()}); whatever follows {@code compile}, it prints, writes
 * and exits as the whole {@code starl} command line does.
 */
class CompileCommandLineTest {

    @TempDir
    Path dir;

    @Test
    void theCompileCommandAloneDoesWhatTheWholeCommandLineDoes() throws IOException {
        CompileInputs inputs = CompileInputs.in(dir);
        Path good = inputs.good();
        Path bad = inputs.bad();
        Path jar = dir.resolve("out").resolve("f.jar");
        List<List<String>> argumentLists = List.of(
                List.of("compile"),
                List.of("compile", "--help"),
                List.of("compile", "-h"),
                List.of("compile", "--version"),
                List.of("compile", "--no-such-option", good.toString()),
                List.of("compile", good.toString(), "more.starl"),
                List.of("compile", good.toString(), "-o"),
                List.of("compile", dir.resolve("none.starl").toString()),
                List.of("compile", bad.toString()),
                List.of("compile", bad.toString(), "--debug"),
                List.of("compile", good.toString(), "-o", jar.toString(), "--emit-java", dir.resolve("java").toString()),
                List.of("compile", good.toString(), "-o", good.toString() + "/x.jar"),
                List.of("compile", "help"));
        for (List<String> args : argumentLists) {
            String[] argv = args.toArray(String[]::new);
            CliRun whole = CliRun.of(argv);
            byte[] wholeJar = Files.exists(jar) ? Files.readAllBytes(jar) : null;
            Files.deleteIfExists(jar);
            CliRun alone = CliRun.on(StarlCommand.compileCommandLine(), argv);
            byte[] aloneJar = Files.exists(jar) ? Files.readAllBytes(jar) : null;
            Files.deleteIfExists(jar);
            assertThat(alone).as("starl %s", String.join(" ", args)).isEqualTo(whole);
            assertThat(aloneJar).as("the jar of starl %s", String.join(" ", args)).isEqualTo(wholeJar);
        }
        assertThat(CliRun.on(StarlCommand.compileCommandLine(), "compile", bad.toString()).err())
                .contains("tagret").contains("1 error in " + bad);
    }
}
