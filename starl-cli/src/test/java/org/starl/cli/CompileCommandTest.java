package org.starl.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.jar.JarFile;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

class CompileCommandTest {
    private static final String FORMATION = """
            pid: Int = getId()
            loc: enum{init, calc} = init
            sharedsw pos[pid]: ItemPosition

            initialize()
                pre loc == init
                eff pos[pid] = getPos(); loc = calc
            """;

    @TempDir
    Path dir;




    private Path write(String name, String text) throws IOException {
        Path file = dir.resolve(name);
        Files.writeString(file, text);
        return file;
    }

    @Test
    void compilesAProgramToAJarBesideTheSource() throws IOException {
        Path source = write("my-formation.starl", FORMATION);
        CliRun run = CliRun.of("compile", source.toString());
        assertThat(run.exitCode()).as(run.err()).isZero();
        Path jar = dir.resolve("my-formation.jar");
        assertThat(run.out()).contains("wrote " + jar).contains("org.starl.apps.MyFormation");
        try (JarFile file = new JarFile(jar.toFile())) {
            assertThat(file.getManifest().getMainAttributes().getValue("StarL-Program"))
                    .isEqualTo("org.starl.apps.MyFormation");
            assertThat(file.getManifest().getMainAttributes().getValue("StarL-Source")).isEqualTo("my-formation.starl");
            assertThat(file.stream().map(e -> e.getName()).toList()).containsExactlyInAnyOrder("META-INF/MANIFEST.MF",
                    "org/starl/apps/MyFormation.class", "org/starl/apps/MyFormation$Loc.class");
        }
    }

    @Test
    void writesTheJarAndTheJavaWhereAsked() throws IOException {
        Path source = write("app.starl", FORMATION);
        Path jar = dir.resolve("out.jar");
        CliRun run = CliRun.of("compile", source.toString(), "-o", jar.toString(), "--emit-java", dir.resolve("java").toString());
        assertThat(run.exitCode()).as(run.err()).isZero();
        assertThat(jar).exists();
        assertThat(dir.resolve("java/org/starl/apps/App.java")).content().contains("public final class App extends StarlProgram");
    }

    @Test
    void programErrorsArePrintedGnuStyleWithExitCode65() throws IOException {
        Path source = write("bad.starl", "target: ItemPosition\n\ngo()\n    pre true\n    eff doReachAvoid(tagret, 0)\n");
        CliRun run = CliRun.of("compile", source.toString());
        assertThat(run.exitCode()).isEqualTo(65);
        assertThat(run.err()).contains(source + ":5:22: error[N01]: 'tagret' is not declared; did you mean 'target'?\n"
                + "    eff doReachAvoid(tagret, 0)\n"
                + "                     ^~~~~~\n");
        assertThat(run.err()).contains("1 error in " + source + "; no jar was written.");
        assertThat(dir.resolve("bad.jar")).doesNotExist();
    }

    @Test
    void aMissingArgumentIs64AMissingSource66AndAMissingOutputDirectoryIsMade() throws IOException {
        assertThat(CliRun.of("compile").exitCode()).isEqualTo(64);
        CliRun missing = CliRun.of("compile", dir.resolve("none.starl").toString());
        assertThat(missing.exitCode()).isEqualTo(66);
        assertThat(missing.err()).isEqualTo("starl compile: " + dir.resolve("none.starl") + ": no such file\n");
        Path source = write("app.starl", FORMATION);
        Path jar = dir.resolve("no/such/dir/app.jar");
        CliRun made = CliRun.of("compile", source.toString(), "-o", jar.toString());
        assertThat(made.exitCode()).as(made.err()).isZero();
        assertThat(jar).isRegularFile();
        Path file = write("a-file", "");
        CliRun blocked = CliRun.of("compile", source.toString(), "-o", file.resolve("app.jar").toString());
        assertThat(blocked.exitCode()).isEqualTo(73);
        assertThat(blocked.err()).startsWith("starl compile: cannot create " + file.resolve("app.jar") + ": ");
    }

    @Test
    void aSourceThatIsNotUtf8IsBadInputLocatedAtItsFirstMalformedByte() throws IOException {
        Path source = dir.resolve("latin1.starl");
        Files.write(source, new byte[] {'x', ':', ' ', 'I', 'n', 't', ' ', '/', '/', ' ', (byte) 0xE9, '\n'});
        CliRun run = CliRun.of("compile", source.toString());
        assertThat(run.exitCode()).isEqualTo(65);
        assertThat(run.err()).contains(source + ":1:11: error[L10]: this file is not UTF-8 text: byte 0xE9 at byte offset 10"
                + " cannot be read as UTF-8\nx: Int // \uFFFD\n          ^\n");
        assertThat(run.err()).contains("1 error in " + source + "; no jar was written.");
    }

    @Test
    void aSourceLargerThanALanguageSourceMayBeIsBadInputRefusedBeforeItIsRead() throws IOException {
        Path source = dir.resolve("huge.starl");
        try (java.io.RandomAccessFile file = new java.io.RandomAccessFile(source.toFile(), "rw")) {
            file.setLength(3L << 30);
        }
        CliRun run = CliRun.of("compile", source.toString());
        assertThat(run.exitCode()).isEqualTo(65);
        assertThat(run.err()).startsWith(source + ":1:1: error[L11]: this file is too large: " + (3L << 30)
                + " bytes, more than the 1048576 a source file may have\n");
    }

    @Test
    void nestingThatOverflowedJavacCompilesAndNestingBeyondTheLimitIsBadInput() throws IOException {
        // 300 calls deep made javac overflow its stack on the command line's thread.
        Path deep = write("deep.starl", "x: Float = " + "abs(".repeat(300) + "1.0" + ")".repeat(300)
                + "\n\ngo()\n    pre true\n    eff log(x)\n");
        CliRun compiled = CliRun.of("compile", deep.toString());
        assertThat(compiled.exitCode()).as(compiled.err()).isZero();
        Path tooDeep = write("too-deep.starl", "x: Bool = " + "!".repeat(1001) + "true\n\ngo()\n    pre x\n    eff log(x)\n");
        CliRun refused = CliRun.of("compile", tooDeep.toString());
        assertThat(refused.exitCode()).isEqualTo(65);
        assertThat(refused.err()).contains(tooDeep + ":1:1011: error[S08]: this expression nests more than 1000 levels deep");
    }

    @Test
    void pastAHundredDiagnosticsTheRestAreCounted() throws IOException {
        StringBuilder text = new StringBuilder("go()\n    pre true\n    eff log(nope0)\n");
        for (int i = 1; i < 130; i++) {
            text.append("        log(nope").append(i).append(")\n");
        }
        Path source = write("many.starl", text.toString());
        CliRun run = CliRun.of("compile", source.toString());
        assertThat(run.exitCode()).isEqualTo(65);
        assertThat(run.err()).contains("'nope99' is not declared").doesNotContain("'nope100' is not declared")
                .contains("and 30 more not shown: the compiler reports the first 100.\n")
                .contains("130 errors in " + source + "; no jar was written.");
    }

    @Test
    void anInternalErrorIsAOneParagraphReportNamingTheStage() throws IOException {
        Path source = write("app.starl", FORMATION);
        CompileCommand failing = new CompileCommand((file, listener) -> {
            throw new IllegalStateException("boom");
        });
        CliRun run = CliRun.on(new CommandLine(failing), source.toString());
        assertThat(run.exitCode()).isEqualTo(70);
        assertThat(run.err()).contains("internal error in the compile stage").contains("boom").contains("--debug")
                .doesNotContain("\tat ");
        assertThat(run.err().strip().lines()).hasSize(1);

        CliRun debug = CliRun.on(new CommandLine(new CompileCommand((file, listener) -> {
            throw new IllegalStateException("boom");
        })), source.toString(), "--debug");
        assertThat(debug.exitCode()).isEqualTo(70);
        assertThat(debug.err()).contains("\tat ");
    }

    @Test
    void runningOutOfMemoryIsSaidInOneLineWithExit70() throws IOException {
        Path source = write("huge.starl", FORMATION);
        CliRun run = CliRun.on(new CommandLine(new CompileCommand((file, listener) -> {
            throw new OutOfMemoryError("Java heap space");
        })), source.toString());
        assertThat(run.exitCode()).isEqualTo(70);
        assertThat(run.err()).contains("the program " + source + " is too large to compile in this JVM's memory (-Xmx")
                .contains("m); run java with a larger -Xmx").doesNotContain("\tat ").doesNotContain("OutOfMemoryError");
        assertThat(run.err().strip().lines()).hasSize(1);
        assertThat(dir.resolve("huge.jar")).doesNotExist();
    }

    @Test
    void warningsDoNotStopTheCompilation() throws IOException {
        Path source = write("quiet.starl", "counter: Int = 0\n");
        CliRun run = CliRun.of("compile", source.toString());
        assertThat(run.exitCode()).isZero();
        assertThat(run.err()).contains("warning[T25]: the program has no guarded-command blocks");
        assertThat(run.out()).contains("1 warning");
    }

    @Test
    void helpNamesTheExitCodes() {
        CliRun run = CliRun.of("compile", "--help");
        assertThat(run.exitCode()).isZero();
        assertThat(run.out()).contains("--emit-java").contains("-o").contains("65");
    }
}
