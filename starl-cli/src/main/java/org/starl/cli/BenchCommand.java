package org.starl.cli;

import java.io.PrintWriter;
import java.util.List;
import java.util.Locale;
import org.starl.bench.Benchmark;
import org.starl.bench.Benchmarks;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Parameters;

/** {@code starl bench [NAME]}: runs the project's benchmarks and prints their figures. */
@Command(name = "bench", mixinStandardHelpOptions = true,
        description = "Run the project's benchmarks and print their figures (all, or those whose name starts with NAME).",
        footerHeading = "%nExamples:%n",
        footer = {"  starl bench --list", "  starl bench sim", "  starl bench race --rounds 5"},
        exitCodeListHeading = "%nExit codes:%n",
        exitCodeList = {"0:run (or listed)", "64:a bad option, or no benchmark has that name",
            "69:a benchmark could not run here (it says why); the others ran",
            "70:internal error (a bug of StarL)"})
final class BenchCommand implements java.util.concurrent.Callable<Integer> {

    @Parameters(arity = "0..1", paramLabel = "NAME", description = "run only benchmarks whose name starts with NAME")
    private String name;

    @CommandLine.Option(names = "--list", description = "list the benchmarks without running them")
    private boolean list;

    @CommandLine.Option(names = "--rounds", paramLabel = "K", defaultValue = "1",
            description = "time each simulation of sim and race K times (at most 50), in turn with the other thread"
                    + " counts, and report the median (default: ${DEFAULT-VALUE})")
    private int rounds;

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() {
        PrintWriter out = spec.commandLine().getOut();
        if (rounds < 1 || rounds > Benchmark.MAX_ROUNDS) {
            spec.commandLine().getErr().println("starl bench: --rounds must be between 1 and " + Benchmark.MAX_ROUNDS
                    + ", not " + rounds);
            return StarlCommand.EXIT_USAGE;
        }
        List<Benchmark> selected = Benchmarks.all().stream()
                .filter(benchmark -> name == null || benchmark.name().startsWith(name))
                .toList();
        if (selected.isEmpty()) {
            spec.commandLine().getErr().println("starl bench: no benchmark is named '" + name + "'; available: "
                    + String.join(", ", Benchmarks.all().stream().map(Benchmark::name).toList()));
            return StarlCommand.EXIT_USAGE;
        }
        int exitCode = StarlCommand.EXIT_OK;
        for (Benchmark benchmark : selected) {
            out.printf(Locale.ROOT, "%s — %s%n", benchmark.name(), benchmark.description());
            if (list) {
                continue;
            }
            out.flush();
            List<Benchmark.Figure> figures;
            try {
                figures = benchmark.run(rounds);
            } catch (Benchmark.CannotRunHere missing) {
                spec.commandLine().getErr().println("starl bench: " + benchmark.name() + " cannot run here: "
                        + missing.getMessage());
                spec.commandLine().getErr().flush();
                exitCode = StarlCommand.EXIT_UNAVAILABLE;
                continue;
            }
            for (Benchmark.Figure figure : figures) {
                out.printf(Locale.ROOT, "  %-44s %14s %s%n", figure.name(), format(figure.value()), figure.unit());
            }
            out.flush();
        }
        return exitCode;
    }

    private static String format(double value) {
        double magnitude = Math.abs(value);
        if (magnitude >= 1e5 || (value == Math.rint(value) && magnitude < 1e5)) {
            return String.format(Locale.ROOT, "%,.0f", value);
        }
        return String.format(Locale.ROOT, magnitude >= 100 ? "%.1f" : "%.3f", value);
    }
}
