package org.starl.cli;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.TimeUnit;

/**
 * Makes the class-data-sharing archive that {@code bin/starl} starts the JVM with
 * ({@code starl-cli/target/starl.jsa}, docs/reference/cli.md, "Start-up"): a static AppCDS
 * archive of the classes that {@code starl compile} loads, the JDK's, javac's and picocli's among
 * them, parsed and verified once at build time instead of at every start. The build runs it after shading the jar:
 * {@code java -cp starl.jar org.starl.cli.StartupArchive starl.jar starl.jsa app.starl}.
 *
 * <p>The archive is written under another name and moved into place only once a JVM has started
 * with it: a JDK 17 that maps a truncated archive crashes rather than ignoring it, so a half-written
 * one must never carry the name the launcher looks for. If anything goes wrong there is no archive,
 * the launcher starts the JVM without one, and the build goes on (the archive only saves time).
 */
public final class StartupArchive {
    /**
     * The JVM options under which {@code starl compile} runs from the launcher, and so the
     * training run: a single compilation is over before the JIT's optimising tier pays off, and
     * one JIT thread, inlining less, leaves the two cores to javac and its warm-up (bin/starl says why).
     */
    static final List<String> COMPILE_OPTIONS = List.of("-XX:TieredStopAtLevel=1", "-XX:+UseSerialGC",
            "-XX:CICompilerCount=1", "-XX:C1MaxInlineSize=15", "-XX:-UsePerfData");
    /** Options that keep the JVM from printing anything about an archive it cannot use. */
    static final List<String> QUIET = List.of("-Xshare:auto", "-Xlog:cds=off", "-Xlog:cds+dynamic=off");

    private static final long RUN_LIMIT_S = 300;

    private StartupArchive() {
    }

    /**
     * {@code JAR ARCHIVE PROGRAM}: makes {@code ARCHIVE} for {@code JAR} by compiling the StarL
     * program {@code PROGRAM} once. Prints what it did; exits 0 whatever happened, 64 on bad arguments.
     */
    public static void main(String[] args) {
        if (args.length != 3) {
            System.err.println("usage: java -cp starl.jar " + StartupArchive.class.getName() + " JAR ARCHIVE PROGRAM.starl");
            System.exit(StarlCommand.EXIT_USAGE);
        }
        Path archive = Path.of(args[1]);
        try {
            make(Path.of(args[0]), archive, Path.of(args[2]));
            System.out.println("starl: made the start-up archive " + archive);
        } catch (IOException | RuntimeException e) {
            System.out.println("starl: made no start-up archive (" + e.getMessage() + "); bin/starl starts without one");
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            System.out.println("starl: made no start-up archive (interrupted)");
        }
    }

    /**
     * Makes {@code archive} for {@code jar}: removes any old one first, records the classes of a
     * compilation of {@code program} and of the compile command's help with the JVM that runs this
     * method, checks that a JVM starts
     * with the result, and only then moves it to {@code archive}.
     *
     * @throws IOException if a run fails or the archive cannot be written; {@code archive} is then absent
     */
    static void make(Path jar, Path archive, Path program) throws IOException, InterruptedException {
        Files.deleteIfExists(archive);
        Path work = Files.createDirectories(archive.resolveSibling(archive.getFileName() + ".work"));
        Path written = work.resolve("starl.jsa");
        Files.deleteIfExists(written);
        Path classList = work.resolve("classes.lst");
        Files.deleteIfExists(classList);
        // Two training runs: a plain compile, which runs without picocli (PlainCompileLine), and the
        // compile command's help, which loads picocli and the compile command as every other
        // command line does; the archive holds the classes of both.
        Set<String> classes = new LinkedHashSet<>();
        classes.addAll(trainingRun(jar, work, "compile", "compile", program.toAbsolutePath().toString(),
                "-o", work.resolve("training.jar").toString(), "--emit-java", work.resolve("java").toString()));
        classes.addAll(trainingRun(jar, work, "help", "compile", "--help"));
        Files.write(classList, classes, StandardCharsets.UTF_8);
        // A static archive, of the JDK's classes and the jar's that the training run loaded: a
        // dynamic one (-XX:ArchiveClassesAtExit) leaves out picocli's classes, whose class-file
        // version (49, Java 5) JDK 17 archives only in a static archive.
        run(List.of("-Xshare:dump", "-XX:SharedClassListFile=" + classList.toAbsolutePath(),
                "-XX:SharedArchiveFile=" + written.toAbsolutePath(), "-Xlog:cds=off", "-cp",
                jar.toAbsolutePath().toString()), work, "the archive's dump");
        if (!Files.isRegularFile(written)) {
            throw new IOException("the dump wrote no archive");
        }
        // -Xshare:on: a JVM that cannot use the archive refuses to start instead of going on without it.
        run(List.of("-XX:SharedArchiveFile=" + written.toAbsolutePath(), "-Xshare:on", "-Xlog:cds=off",
                "-Xlog:cds+dynamic=off", "-jar", jar.toAbsolutePath().toString(), "--version"), work, "the check of the archive");
        Files.move(written, archive, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
    }

    /**
     * The classes that {@code java -jar JAR ARGS...} loads under the compile's options, as
     * {@code -XX:DumpLoadedClassList} lists them, in the order it loaded them.
     */
    private static List<String> trainingRun(Path jar, Path work, String name, String... args)
            throws IOException, InterruptedException {
        Path listed = work.resolve("classes-" + name + ".lst");
        Files.deleteIfExists(listed);
        List<String> training = new ArrayList<>(List.of("-XX:DumpLoadedClassList=" + listed.toAbsolutePath()));
        training.addAll(COMPILE_OPTIONS);
        training.addAll(List.of("-jar", jar.toAbsolutePath().toString()));
        training.addAll(List.of(args));
        run(training, work, "the training run (" + name + ")");
        if (!Files.isRegularFile(listed)) {
            throw new IOException("the training run (" + name + ") listed no classes");
        }
        return Files.readAllLines(listed, StandardCharsets.UTF_8);
    }

    /** Runs this JVM's {@code java} with {@code options} in {@code work}; its output goes to a log there. */
    private static void run(List<String> options, Path work, String what) throws IOException, InterruptedException {
        List<String> command = new ArrayList<>();
        command.add(Path.of(System.getProperty("java.home"), "bin", "java").toString());
        command.addAll(options);
        Path log = work.resolve("run.log");
        Process process = new ProcessBuilder(command).directory(work.toFile()).redirectErrorStream(true)
                .redirectOutput(log.toFile()).start();
        if (!process.waitFor(RUN_LIMIT_S, TimeUnit.SECONDS)) {
            process.destroyForcibly();
            throw new IOException(what + " took longer than " + RUN_LIMIT_S + " s");
        }
        if (process.exitValue() != 0) {
            String output = Files.readString(log, StandardCharsets.UTF_8).strip();
            throw new IOException(what + " exited with " + process.exitValue()
                    + (output.isEmpty() ? "" : ": " + output.lines().reduce((first, last) -> last).orElse("")));
        }
    }
}
