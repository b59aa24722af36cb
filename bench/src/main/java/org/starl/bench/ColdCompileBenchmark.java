package org.starl.bench;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.net.URISyntaxException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import org.apache.commons.math3.stat.descriptive.rank.Median;

/**
 * What a user waits for: {@code bin/starl compile} of the paper's formation program, each a
 * fresh JVM from process start, against {@code bin/starl --version}, alternately, so that the
 * machine's drift falls on both alike. Reports the medians and their ratio (the aim: a compile
 * within 1.5 times {@code --version}). It runs the launcher of the checkout whose
 * {@code starl-cli/target/starl.jar} runs it, with that checkout's formation program.
 */
public final class ColdCompileBenchmark implements Benchmark {
    /** Pairs timed in a round: {@code --rounds K} times 15 K. */
    static final int PAIRS_PER_ROUND = 15;
    private static final int STDERR_SHOWN = 2_000;

    /** Runs one command line of the launcher to its end and returns its wall time, ms. */
    interface Launcher {
        double runMs(List<String> arguments);
    }

    private final Optional<Launcher> launcher;
    private final Path program;

    /** The benchmark of the checkout that holds the running jar, if it is one. */
    public ColdCompileBenchmark() {
        Optional<Path> root = checkoutOf(runningJar());
        this.launcher = root.map(dir -> new ProcessLauncher(dir.resolve("bin/starl")));
        this.program = root.map(dir -> dir.resolve("apps/formation/formation.starl")).orElse(null);
    }

    ColdCompileBenchmark(Launcher launcher, Path program) {
        this.launcher = Optional.of(launcher);
        this.program = program;
    }

    @Override
    public String name() {
        return "compile-cold";
    }

    @Override
    public String description() {
        return "bin/starl compile of formation against bin/starl --version, fresh JVMs, alternately: medians and ratio";
    }

    @Override
    public List<Figure> run() {
        return run(1);
    }

    /** Times {@value #PAIRS_PER_ROUND} pairs a round, after one untimed pair. */
    @Override
    public List<Figure> run(int rounds) {
        if (rounds < 1 || rounds > MAX_ROUNDS) {
            throw new IllegalArgumentException("rounds must be in 1.." + MAX_ROUNDS + ", not " + rounds);
        }
        int pairs = rounds * PAIRS_PER_ROUND;
        Launcher starl = launcher.orElseThrow(() -> new CannotRunHere("it times bin/starl of a StarL checkout, "
                + "and runs only from that checkout's starl-cli/target/starl.jar (bin/starl bench does)"));
        Path out;
        try {
            out = Files.createTempDirectory("starl-bench-compile").resolve("formation.jar");
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        List<String> version = List.of("--version");
        List<String> compile = List.of("compile", program.toString(), "-o", out.toString());
        // Untimed: it fills the file cache, and the launcher builds the jar first if the sources are newer.
        starl.runMs(version);
        starl.runMs(compile);
        double[] versionMs = new double[pairs];
        double[] compileMs = new double[pairs];
        for (int i = 0; i < pairs; i++) {
            versionMs[i] = starl.runMs(version);
            compileMs[i] = starl.runMs(compile);
        }
        double versionMedianMs = new Median().evaluate(versionMs);
        double compileMedianMs = new Median().evaluate(compileMs);
        List<Figure> figures = new ArrayList<>();
        figures.add(new Figure("--version, median of " + pairs, versionMedianMs, "ms"));
        figures.add(new Figure("compile formation, median of " + pairs, compileMedianMs, "ms"));
        figures.add(new Figure("compile / --version (aim: at most 1.5)", compileMedianMs / versionMedianMs, "x"));
        return figures;
    }

    /** Where the code runs from: a jar or a classes directory; null if unknown. */
    private static Path runningJar() {
        try {
            var source = ColdCompileBenchmark.class.getProtectionDomain().getCodeSource();
            return source == null ? null : Path.of(source.getLocation().toURI());
        } catch (URISyntaxException | IllegalArgumentException | SecurityException unknown) {
            return null;
        }
    }

    /** The checkout whose {@code starl-cli/target/starl.jar} is {@code jar}, if it has its launcher and formation. */
    static Optional<Path> checkoutOf(Path jar) {
        if (jar == null || !jar.getFileName().toString().equals("starl.jar")) {
            return Optional.empty();
        }
        Path target = jar.toAbsolutePath().getParent();
        Path module = target == null ? null : target.getParent();
        Path root = module == null ? null : module.getParent();
        if (root == null || !target.getFileName().toString().equals("target")
                || !module.getFileName().toString().equals("starl-cli")) {
            return Optional.empty();
        }
        boolean complete = Files.isExecutable(root.resolve("bin/starl"))
                && Files.isRegularFile(root.resolve("apps/formation/formation.starl"));
        return complete ? Optional.of(root) : Optional.empty();
    }

    /** The launcher run as a process, its output discarded, its errors kept in case it fails. */
    private record ProcessLauncher(Path starl) implements Launcher {
        @Override
        public double runMs(List<String> arguments) {
            List<String> command = new ArrayList<>();
            command.add(starl.toString());
            command.addAll(arguments);
            try {
                Path errors = Files.createTempFile("starl-bench-compile", ".err");
                try {
                    ProcessBuilder builder = new ProcessBuilder(command)
                            .redirectOutput(ProcessBuilder.Redirect.DISCARD)
                            .redirectError(errors.toFile());
                    Stopwatch watch = Stopwatch.start();
                    int exit = builder.start().waitFor();
                    double ms = watch.elapsedNanos() / 1e6;
                    if (exit != 0) {
                        String said = Files.readString(errors, StandardCharsets.UTF_8);
                        throw new CannotRunHere("'" + String.join(" ", command) + "' exited with " + exit + ": "
                                + said.substring(0, Math.min(said.length(), STDERR_SHOWN)).strip());
                    }
                    return ms;
                } finally {
                    Files.deleteIfExists(errors);
                }
            } catch (IOException e) {
                throw new CannotRunHere("could not run " + starl + ": " + e.getMessage());
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new CannotRunHere("interrupted while " + starl + " ran");
            }
        }
    }
}
