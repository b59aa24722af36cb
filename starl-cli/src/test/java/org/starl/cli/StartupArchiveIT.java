package org.starl.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.net.URISyntaxException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.FileTime;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.MethodOrderer;
import org.junit.jupiter.api.Order;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestMethodOrder;
import org.junit.jupiter.api.io.TempDir;

/**
 * bin/starl with the start-up archive ({@link StartupArchive}): it compiles as {@code java -jar}
 * does, byte for byte and message for message, loads the compiler's classes from the archive, and
 * passes over an archive it must not use in silence. It needs the shaded jar, so it runs in the
 * package phase after the build has made the jar and its archive. The launcher runs in a copy of
 * the tree's layout (bin/starl, starl-cli/target/starl.jar) with nothing in it to build.
 */
@TestMethodOrder(MethodOrderer.OrderAnnotation.class)
class StartupArchiveIT {
    private static final Path BUILT_JAR = Path.of("target", "starl.jar");
    private static final Path BUILT_ARCHIVE = Path.of("target", "starl.jsa");
    private static final Path PROGRAM = Path.of("..", "apps", "formation", "formation.starl").toAbsolutePath();
    /** A name error, with its "did you mean". */
    private static final String BAD_PROGRAM = "target: ItemPosition\n\ngo()\n    pre true\n    eff doReachAvoid(tagret, 0)\n";

    @TempDir
    static Path root;
    private static Path launcher;
    private static Path jar;
    private static Path archive;

    @BeforeAll
    static void layOutTheTreeAndMakeItsArchive() throws IOException, InterruptedException, URISyntaxException {
        // Run by name (-Dtest) in the test phase, before the package phase has shaded this code.
        Path classes = Path.of(StartupArchive.class.getProtectionDomain().getCodeSource().getLocation().toURI());
        assumeTrue(Files.isRegularFile(BUILT_JAR) && Files.getLastModifiedTime(BUILT_JAR)
                .compareTo(Files.getLastModifiedTime(classes.resolve("org/starl/cli/StartupArchive.class"))) >= 0,
                "the shaded jar is older than the classes: it is made in the package phase");
        launcher = Files.copy(Path.of("..", "bin", "starl"), Files.createDirectories(root.resolve("bin")).resolve("starl"));
        Path target = Files.createDirectories(root.resolve("starl-cli").resolve("target"));
        jar = Files.copy(BUILT_JAR, target.resolve("starl.jar"));
        archive = target.resolve("starl.jsa");
        // As the build makes it.
        Run made = run(Map.of(), "java", "-cp", jar.toString(), StartupArchive.class.getName(), jar.toString(),
                archive.toString(), PROGRAM.toString());
        assertThat(made.out()).as(made.err()).startsWith("starl: made the start-up archive");
        assertThat(archive).isRegularFile();
    }

    @Test
    @Order(1)
    void theBuildMadeAnArchiveForItsJar() throws IOException {
        assertThat(BUILT_ARCHIVE).isRegularFile();
        assertThat(Files.getLastModifiedTime(BUILT_ARCHIVE)).isGreaterThan(Files.getLastModifiedTime(BUILT_JAR));
        assertThat(BUILT_ARCHIVE.resolveSibling("starl.jsa.work").resolve("starl.jsa")).doesNotExist();
    }

    @Test
    @Order(2)
    void compileLoadsTheCompilersClassesFromTheArchive() throws IOException, InterruptedException {
        Path loaded = root.resolve("loaded.txt");
        Run run = launcher(Map.of("STARL_JAVA_OPTS", "-Xlog:class+load=info:file=" + loaded), "compile",
                PROGRAM.toString(), "-o", root.resolve("loaded.jar").toString());
        assertThat(run.exit()).as(run.err()).isZero();
        // A plain compile line runs without picocli (PlainCompileLine); the help of the command comes from it.
        assertThat(Files.readString(loaded))
                .contains("org.starl.lang.StarlCompiler source: shared objects file")
                .contains("com.sun.tools.javac.main.JavaCompiler source: shared objects file")
                .doesNotContain("picocli.CommandLine ");
        Path loadedByHelp = root.resolve("loaded-help.txt");
        Run help = launcher(Map.of("STARL_JAVA_OPTS", "-Xlog:class+load=info:file=" + loadedByHelp), "compile", "--help");
        assertThat(help.exit()).as(help.err()).isZero();
        assertThat(Files.readString(loadedByHelp))
                .contains("picocli.CommandLine source: shared objects file")
                .contains("org.starl.cli.CompileCommand source: shared objects file");
    }

    @Test
    @Order(2)
    void everyCommandStartsFromTheArchive() throws IOException, InterruptedException {
        Path loaded = root.resolve("loaded-version.txt");
        Run run = launcher(Map.of("STARL_JAVA_OPTS", "-Xlog:class+load=info:file=" + loaded), "--version");
        assertThat(run.exit()).as(run.err()).isZero();
        assertThat(Files.readString(loaded)).contains("picocli.CommandLine source: shared objects file");
    }

    @Test
    @Order(2)
    void theSimulatingCommandsGetTheThroughputCollectorAndCompileTheSerialOne() throws IOException, InterruptedException {
        assertThat(collectorOf(Map.of(), "sim", "--help")).isEqualTo("Parallel");
        assertThat(collectorOf(Map.of(), "bench", "--list")).isEqualTo("Parallel");
        assertThat(collectorOf(Map.of(), "compile", "--help")).isEqualTo("Serial");
    }

    @Test
    @Order(2)
    void aCollectorChosenInStarlJavaOptsIsTheOne() throws IOException, InterruptedException {
        // The JVM refuses two collectors; the launcher must not add its own beside the user's.
        assertThat(collectorOf(Map.of("STARL_JAVA_OPTS", "-XX:+UseSerialGC"), "sim", "--help")).isEqualTo("Serial");
        assertThat(collectorOf(Map.of("STARL_JAVA_OPTS", "-XX:+UseParallelGC"), "compile", "--help"))
                .isEqualTo("Parallel");
    }

    /** The collector the JVM says it uses for {@code args} run by the launcher, as -Xlog:gc names it. */
    private static String collectorOf(Map<String, String> env, String... args) throws IOException, InterruptedException {
        Path log = root.resolve("gc.log");
        Files.deleteIfExists(log);
        String options = (env.getOrDefault("STARL_JAVA_OPTS", "") + " -Xlog:gc:file=" + log).trim();
        Run run = launcher(Map.of("STARL_JAVA_OPTS", options), args);
        assertThat(run.exit()).as(run.err()).isZero();
        String using = Files.readAllLines(log).stream().filter(line -> line.contains("Using ")).findFirst().orElseThrow();
        return using.substring(using.indexOf("Using ") + "Using ".length()).trim();
    }

    @Order(3)
    void compileWritesTheSameJarJavaAndMessagesAsWithoutTheArchive() throws IOException, InterruptedException {
        Compiled with = compile(true, PROGRAM);
        Compiled without = compile(false, PROGRAM);
        assertThat(with.run()).isEqualTo(without.run());
        assertThat(with.run().exit()).isZero();
        assertThat(with.run().out()).contains("wrote " + root.resolve("out.jar"));
        assertThat(with.jar()).isEqualTo(without.jar());
        assertThat(with.java()).isEqualTo(without.java()).contains("class Formation");
    }

    @Test
    @Order(4)
    void theDiagnosticsAreTheSameAsWithoutTheArchive() throws IOException, InterruptedException {
        Path bad = Files.writeString(root.resolve("bad.starl"), BAD_PROGRAM);
        Run with = launcher(Map.of(), "compile", bad.toString());
        Run without = plain("compile", bad.toString());
        assertThat(with).isEqualTo(without);
        assertThat(with.exit()).isEqualTo(StarlCommand.EXIT_BAD_INPUT);
        assertThat(with.err()).contains("error[").contains("tagret").contains("no jar was written");
        assertThat(with.out()).isEmpty();
    }

    @Test
    @Order(5)
    void anArchiveOlderThanTheJarIsNotUsed() throws IOException, InterruptedException {
        Files.setLastModifiedTime(jar, FileTime.fromMillis(Files.getLastModifiedTime(archive).toMillis() + 5_000));
        assertThat(compileWithoutTheArchivesClasses()).isEqualTo(compile(false, PROGRAM));
    }

    @Test
    @Order(6)
    void anArchiveForAnotherJarIsPassedOverInSilence() throws IOException, InterruptedException {
        // Newer than the jar, so the launcher passes it; but the jar is not the one it was made for.
        Files.setLastModifiedTime(archive, FileTime.fromMillis(Files.getLastModifiedTime(jar).toMillis() + 5_000));
        assertThat(compileWithoutTheArchivesClasses()).isEqualTo(compile(false, PROGRAM));
    }

    @Test
    @Order(7)
    void aFileThatIsNoArchiveIsPassedOverInSilence() throws IOException, InterruptedException {
        Files.writeString(archive, "not an archive\n");
        Files.setLastModifiedTime(archive, FileTime.fromMillis(Files.getLastModifiedTime(jar).toMillis() + 5_000));
        assertThat(compileWithoutTheArchivesClasses()).isEqualTo(compile(false, PROGRAM));
    }

    /** The launcher's compile of the program, checking that no class came from the archive. */
    private static Compiled compileWithoutTheArchivesClasses() throws IOException, InterruptedException {
        Path loaded = root.resolve("not-loaded.txt");
        Files.deleteIfExists(loaded);
        Compiled compiled = compile(true, PROGRAM, "-Xlog:class+load=info:file=" + loaded);
        assertThat(Files.readString(loaded)).contains("org.starl.lang.StarlCompiler source: ")
                .doesNotContain("org.starl.lang.StarlCompiler source: shared objects file");
        return compiled;
    }

    /**
     * Compiles {@code program} to {@code out.jar} and {@code out-java} in the root, by the launcher or
     * by {@code java -jar}; what it printed, the jar and the Java, the outputs then removed.
     */
    private static Compiled compile(boolean launched, Path program, String... javaOptions)
            throws IOException, InterruptedException {
        Path out = root.resolve("out.jar");
        Path java = root.resolve("out-java");
        String[] args = {"compile", program.toString(), "-o", out.toString(), "--emit-java", java.toString()};
        Run run = launched ? launcher(Map.of("STARL_JAVA_OPTS", String.join(" ", javaOptions)), args) : plain(args);
        Path source = java.resolve("org/starl/apps/Formation.java");
        Compiled compiled = new Compiled(run, Files.readAllBytes(out), Files.readString(source));
        Files.delete(out);
        Files.delete(source);
        return compiled;
    }

    private static Run launcher(Map<String, String> env, String... args) throws IOException, InterruptedException {
        List<String> command = new ArrayList<>(List.of("/bin/sh", launcher.toString()));
        command.addAll(List.of(args));
        return run(env, command.toArray(String[]::new));
    }

    /** {@code java -jar starl.jar ARGS}, as without the launcher. */
    private static Run plain(String... args) throws IOException, InterruptedException {
        List<String> command = new ArrayList<>(List.of("java", "-jar", jar.toString()));
        command.addAll(List.of(args));
        return run(Map.of(), command.toArray(String[]::new));
    }

    private static Run run(Map<String, String> env, String... command) throws IOException, InterruptedException {
        Path out = Files.createTempFile(root, "out", ".txt");
        Path err = Files.createTempFile(root, "err", ".txt");
        ProcessBuilder builder = new ProcessBuilder(command).directory(root.toFile())
                .redirectOutput(out.toFile()).redirectError(err.toFile());
        builder.environment().remove("STARL_JAVA_OPTS");
        builder.environment().putAll(env);
        Process process = builder.start();
        assertThat(process.waitFor(5, TimeUnit.MINUTES)).as("%s finished", List.of(command)).isTrue();
        return new Run(process.exitValue(), Files.readString(out, StandardCharsets.UTF_8),
                Files.readString(err, StandardCharsets.UTF_8));
    }

    private record Run(int exit, String out, String err) {
    }

    private record Compiled(Run run, byte[] jar, String java) {
        @Override
        public boolean equals(Object other) {
            return other instanceof Compiled that && run.equals(that.run) && java.equals(that.java)
                    && Arrays.equals(jar, that.jar);
        }

        @Override
        public int hashCode() {
            return run.hashCode();
        }

        @Override
        public String toString() {
            return run + ", jar of " + jar.length + " bytes";
        }
    }
}
