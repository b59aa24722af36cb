package org.starl.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Base64;
import java.util.List;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/**
 * Plain {@code starl compile} lines run without picocli ({@link PlainCompileLine}); for every line
 * it recognizes, the run prints, writes and exits exactly as picocli's compile command does, and
 * every other line is left to picocli.
 */
class PlainCompileLineTest {

    @TempDir
    Path dir;

    private static Optional<CompileRequest> recognize(String... words) {
        return PlainCompileLine.recognize(List.of(words));
    }

    @Test
    void theFormsOfAPlainLineAreRecognized() {
        assertThat(recognize("a.starl")).contains(new CompileRequest(Path.of("a.starl"), null, null, false));
        assertThat(recognize("a.starl", "-o", "out/a.jar", "--emit-java", "java", "--debug"))
                .contains(new CompileRequest(Path.of("a.starl"), Path.of("out/a.jar"), Path.of("java"), true));
        assertThat(recognize("--debug", "--output", "a.jar", "a.starl"))
                .contains(new CompileRequest(Path.of("a.starl"), Path.of("a.jar"), null, true));
        assertThat(recognize("--output=a.jar", "--emit-java=j", "a.starl"))
                .contains(new CompileRequest(Path.of("a.starl"), Path.of("a.jar"), Path.of("j"), false));
        assertThat(recognize("help")).contains(new CompileRequest(Path.of("help"), null, null, false));
    }

    @Test
    void everythingElseIsLeftToPicocli() {
        List<List<String>> others = List.of(
                List.of(),
                List.of("--help"), List.of("-h"), List.of("--version"), List.of("-V"), List.of("-hV"),
                List.of("--no-such-option", "a.starl"),
                List.of("a.starl", "b.starl"),
                List.of("a.starl", "-o"), List.of("a.starl", "--emit-java"),
                List.of("a.starl", "-o", "a.jar", "-o", "b.jar"),
                List.of("a.starl", "-o", "a.jar", "--output=b.jar"),
                List.of("a.starl", "--emit-java", "j", "--emit-java", "k"),
                List.of("a.starl", "--debug", "--debug"), List.of("a.starl", "--debug=true"),
                List.of("a.starl", "-o", "-x.jar"), List.of("a.starl", "-oa.jar"), List.of("a.starl", "-o=a.jar"),
                List.of("a.starl", "--output="), List.of("a.starl", "-o", ""), List.of(""),
                List.of("--", "a.starl"), List.of("-", "a.starl"),
                List.of("@args.txt"), List.of("a.starl", "-o", "@a.jar"),
                List.of("a\0.starl"), List.of("a.starl", "--OUTPUT", "a.jar"));
        for (List<String> words : others) {
            assertThat(PlainCompileLine.recognize(words)).as("%s", words).isEmpty();
        }
    }

    @Test
    void aPlainLineDoesWhatPicocliDoes() throws IOException {
        CompileInputs inputs = CompileInputs.in(dir);
        Path good = inputs.good();
        Path bad = inputs.bad();
        Path jar = dir.resolve("out").resolve("f.jar");
        Path besideTheSource = dir.resolve("formation.jar");
        Path java = dir.resolve("java");
        Path blocker = Files.writeString(dir.resolve("a-file"), "not a directory");
        List<List<String>> lines = List.of(
                List.of(good.toString()),
                List.of(good.toString(), "-o", jar.toString()),
                List.of("--output=" + jar, good.toString(), "--emit-java=" + java),
                List.of(good.toString(), "-o", jar.toString(), "--emit-java", java.toString(), "--debug"),
                List.of(dir.resolve("none.starl").toString()),
                List.of(dir.toString()),
                List.of(bad.toString()),
                List.of(bad.toString(), "--debug"),
                List.of(good.toString(), "-o", blocker + "/x.jar"),
                List.of(good.toString(), "--emit-java", blocker.toString()),
                List.of("help"));
        for (List<String> words : lines) {
            CompileRequest request = PlainCompileLine.recognize(words).orElseThrow();
            for (String name : List.of("starl compile", StarlCommand.STARLC)) {
                List<String> argv = new ArrayList<>(words);
                CommandLine picocli = name.equals(StarlCommand.STARLC) ? StarlCommand.starlcCommandLine()
                        : StarlCommand.compileCommandLine();
                if (!name.equals(StarlCommand.STARLC)) {
                    argv.add(0, "compile");
                }
                CliRun byPicocli = CliRun.on(picocli, argv.toArray(String[]::new));
                List<String> picocliFiles = takeOutputs(jar, besideTheSource, java);
                CliRun plain = plainRun(request, name);
                List<String> plainFiles = takeOutputs(jar, besideTheSource, java);
                assertThat(plain).as("%s %s", name, words).isEqualTo(byPicocli);
                assertThat(plainFiles).as("what %s %s wrote", name, words).isEqualTo(picocliFiles);
            }
        }
        // The lines above reach every way out: written, no input, bad input, cannot create.
        assertThat(plainRun(PlainCompileLine.recognize(List.of(good.toString(), "-o", jar.toString())).orElseThrow(),
                "starl compile")).satisfies(run -> {
                    assertThat(run.exitCode()).isZero();
                    assertThat(run.out()).isEqualTo("starl compile: wrote " + jar + " (org.starl.apps.Formation)\n");
                });
        assertThat(plainRun(new CompileRequest(bad, null, null, false), "starlc").exitCode()).isEqualTo(65);
        assertThat(plainRun(new CompileRequest(dir.resolve("none.starl"), null, null, false), "starlc"))
                .isEqualTo(new CliRun(66, "", "starlc: " + dir.resolve("none.starl") + ": no such file\n"));
        assertThat(plainRun(new CompileRequest(good, blocker.resolve("x.jar"), null, false), "starl compile").exitCode())
                .isEqualTo(73);
    }

    private static CliRun plainRun(CompileRequest request, String name) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        int exitCode = StarlCommand.compilePlain(request, name, new PrintWriter(out, true), new PrintWriter(err, true));
        return new CliRun(exitCode, out.toString(), err.toString());
    }

    /** The bytes of each output, in Base64 ("none" where there is none), removing them for the next run. */
    private static List<String> takeOutputs(Path jar, Path besideTheSource, Path java) throws IOException {
        List<String> taken = new ArrayList<>();
        for (Path file : List.of(jar, besideTheSource, java.resolve("org/starl/apps/Formation.java"))) {
            taken.add(Files.exists(file) ? Base64.getEncoder().encodeToString(Files.readAllBytes(file)) : "none");
            Files.deleteIfExists(file);
        }
        return taken;
    }
}
