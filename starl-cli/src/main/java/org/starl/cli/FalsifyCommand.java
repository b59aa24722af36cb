package org.starl.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.starl.sim.check.RobustnessValue;
import org.starl.sim.text.Counted;
import org.starl.sweep.falsify.FalsifyOutput;
import org.starl.sweep.falsify.FalsifyRun;
import org.starl.sweep.falsify.Falsifier;
import org.starl.sweep.falsify.Method;
import org.starl.sweep.falsify.Search;
import org.starl.sweep.falsify.SearchException;
import org.starl.sweep.falsify.SearchLimits;
import org.starl.sweep.falsify.SearchLoader;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code starl falsify SCENARIO.json --search SEARCH.json -o DIR}: searches a box of the
 * scenario's values for the run of the smallest robustness value (a counterexample if it is
 * negative), by CMA-ES or at random, and writes the worst run as a scenario that reproduces it.
 */
@Command(name = "falsify", mixinStandardHelpOptions = true,
        description = {"Search a box of a scenario's values for a run that fails (docs/falsify.md).",
            "Minimises a robustness value (negative: a property fails or a goal is missed) by CMA-ES or at random; "
                + "the worst run is written as DIR/counterexample.json, which starl sim reproduces byte for byte."},
        footerHeading = "%nExamples:%n",
        footer = {"  starl falsify examples/wall-tour.json --search examples/falsify/wall-tour-deadline.search.json -o out/falsify",
            "  starl falsify examples/wall-tour.json --search examples/falsify/wall-tour-deadline.search.json -o out/random "
                + "--method random --budget 200",
            "  starl sim out/falsify/counterexample.json --trace out/again.jsonl"},
        exitCodeListHeading = "%nExit codes:%n",
        exitCodeList = {"0:no counterexample within the budget (no run's objective was negative)",
            "1:a counterexample was found (a run's objective was negative)",
            "64:a bad option",
            "65:a bad search file, scenario or program (the message names the file, line, column and key)",
            "66:the scenario or the search file does not exist or cannot be read",
            "70:internal error (a bug of StarL)",
            "73:DIR or its files cannot be written",
            "130:interrupted by Ctrl-C: the runs done are written"})
final class FalsifyCommand implements Callable<Integer> {
    @Parameters(paramLabel = "SCENARIO.json", description = "the scenario whose values are searched")
    private Path scenarioFile;

    @Option(names = "--search", paramLabel = "SEARCH.json", required = true,
            description = "the search file: the box of values, the objective, the method and the budget")
    private Path searchFile;

    @Option(names = {"-o", "--output"}, paramLabel = "DIR", required = true,
            description = "the directory of the counterexample, runs.csv and progress.png (made if missing; files "
                    + "of the same names are replaced)")
    private Path out;

    @Option(names = "--method", paramLabel = "METHOD", description = "cmaes or random (default: the search file's)")
    private Method method;

    @Option(names = "--budget", paramLabel = "N", description = "runs in all (default: the search file's)")
    private Integer budget;

    @Option(names = "--seed", paramLabel = "N", description = "the search's own seed (default: the search file's; "
            + "the runs keep the scenario's seed)")
    private Long seed;

    @Option(names = "--jobs", paramLabel = "N", description = "runs at once (default: the machine's cores); the "
            + "result is the same for every N")
    private Integer jobsOption;

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws Exception {
        PrintWriter stdout = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        int jobs = jobsOption != null ? jobsOption : Runtime.getRuntime().availableProcessors();
        if (jobs < 1) {
            err.println("starl falsify: --jobs must be at least 1, not " + jobs);
            return StarlCommand.EXIT_USAGE;
        }
        if (budget != null && (budget < 1 || budget > SearchLimits.MAX_BUDGET)) {
            err.println(String.format(Locale.ROOT, "starl falsify: --budget must be from 1 to %,d runs, not %d",
                    SearchLimits.MAX_BUDGET, budget));
            return StarlCommand.EXIT_USAGE;
        }
        MissingInputFile.check(scenarioFile);
        MissingInputFile.check(searchFile, "--search");
        Headless.ensure();
        Falsifier falsifier;
        Falsifier.Result result;
        try {
            err.println("falsify: loading " + searchFile + " and checking the box against " + scenarioFile);
            err.flush();
            Search search = new SearchLoader().load(searchFile, scenarioFile);
            search = method != null ? search.withMethod(method) : search;
            search = budget != null ? search.withBudget(budget) : search;
            search = seed != null ? search.withSeed(seed) : search;
            err.println("falsify: compiling the programs");
            err.flush();
            falsifier = new Falsifier(search);
            CannotCreateOutput.directory(out);
            try (FalsifyProgress progress = new FalsifyProgress(err, System.console() != null, search.budget());
                 CtrlC ctrlC = CtrlC.onSignal(falsifier::cancel, "starl-falsify-interrupt")) {
                result = falsifier.run(jobs, progress);
                progress.close();
                FalsifyOutput.Written written;
                try {
                    written = FalsifyOutput.write(falsifier, result, out);
                } catch (IOException e) {
                    throw CannotCreateOutput.writing(out, e);
                }
                print(stdout, result, written, jobs);
                stdout.flush();
            }
        } catch (SearchException e) {
            err.println(e.getMessage());
            return StarlCommand.EXIT_BAD_INPUT;
        }
        if (result.cancelled()) {
            return StarlCommand.EXIT_INTERRUPTED;
        }
        return result.foundCounterexample() ? StarlCommand.EXIT_NEGATIVE : StarlCommand.EXIT_OK;
    }

    private void print(PrintWriter stdout, Falsifier.Result result, FalsifyOutput.Written written, int jobs) {
        Search search = result.search();
        stdout.printf(Locale.ROOT, "falsify %s: %s (%s%s, seed %d) in %.1f s on %s%s%n",
                search.scenarioFile().getFileName(), Counted.of(result.runs().size(), "run"), search.method(),
                search.method() == Method.cmaes ? ", " + Counted.of(Math.min(search.searches(), search.budget()),
                        "search", "searches") : "", search.seed(), result.wallS(), Counted.of(jobs, "job"),
                result.cancelled() ? "; interrupted" : search.stopAtFirst() && result.foundCounterexample()
                        ? "; stopped at the first counterexample" : "");
        stdout.println("objective: the least of " + String.join(", ", search.objective())
                + " (below 0: a counterexample)");
        long refused = result.runs().stream().filter(run -> run.refused() != null).count();
        if (refused > 0) {
            stdout.println("refused by the scenario loader: " + Counted.of((int) refused, "point") + " (runs.csv says why)");
        }
        FalsifyRun worst = result.worst();
        if (worst == null) {
            stdout.println("no run ran: every point was refused");
            stdout.println("runs: " + written.runs());
            return;
        }
        stdout.println("best objective: " + number(worst.objective()) + " at run " + worst.run());
        stdout.println("first counterexample: " + (result.foundCounterexample() ? "run " + result.firstCounterexample()
                : "none within the budget"));
        List<String> values = new ArrayList<>();
        for (int i = 0; i < search.parameters().size(); i++) {
            values.add(search.parameters().get(i).path().text() + " = " + number(worst.values().get(i)));
        }
        stdout.println("worst run " + worst.run() + ": " + String.join(", ", values));
        for (RobustnessValue value : worst.report().values()) {
            stdout.println("  " + value);
        }
        stdout.println("counterexample: " + written.counterexample() + " (trace " + written.trace() + ", figures "
                + out.resolve(FalsifyOutput.FIGURES) + ")");
        stdout.println("runs: " + written.runs() + ", " + written.progress());
        stdout.println("reproduce: starl sim " + written.counterexample() + " --trace "
                + out.resolve("again.jsonl"));
    }

    /** An objective or a parameter's value as the summary writes it: three decimals, or an infinity. */
    static String number(double value) {
        if (Double.isInfinite(value)) {
            return value > 0 ? "+inf" : "-inf";
        }
        return String.format(Locale.ROOT, "%.3f", value);
    }
}
