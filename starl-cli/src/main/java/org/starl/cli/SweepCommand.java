package org.starl.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.starl.runtime.time.WallClock;
import org.starl.sim.text.Counted;
import org.starl.sweep.KeepTraces;
import org.starl.sweep.LocalSweep;
import org.starl.sweep.ResultsTable;
import org.starl.sweep.Sweep;
import org.starl.sweep.SweepException;
import org.starl.sweep.SweepLoader;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code starl sweep SWEEP.json -o DIR}: every run of a sweep, on every core, into a results
 * table in DIR; {@code starl sweep report DIR} and {@code starl sweep query DIR SQL} read it.
 */
@Command(name = "sweep", mixinStandardHelpOptions = true,
        subcommands = {SweepReportCommand.class, SweepQueryCommand.class},
        description = {"Run many simulations: a sweep's scenarios x teams x axes x seeds (docs/sweeps.md).",
            "Runs in parallel; one row per run in DIR/results.duckdb and DIR/runs.parquet; a rerun resumes."},
        footerHeading = "%nExamples:%n",
        footer = {"  starl sweep examples/sweeps/wall-tour-seeds.json -o out/wall-tour-seeds",
            "  starl sweep report out/wall-tour-seeds",
            "  starl sweep query out/wall-tour-seeds \"SELECT team, avg(all_done_s) FROM runs GROUP BY team\""},
        exitCodeListHeading = "%nExit codes:%n",
        exitCodeList = {"0:every run ran (whatever each did: the table tells)",
            "64:a bad option",
            "65:a bad sweep file, scenario or program, a goal naming a variable no program has, or DIR holding "
                + "another sweep's results",
            "66:the sweep file does not exist or cannot be read",
            "70:internal error (a bug of StarL)",
            "73:DIR or its files cannot be written",
            "130:interrupted by Ctrl-C: the finished runs are kept, a rerun does the rest"})
final class SweepCommand implements Callable<Integer> {
    @Parameters(paramLabel = "SWEEP.json", arity = "0..1", description = "the sweep file")
    private Path sweepFile;

    @Option(names = {"-o", "--output"}, paramLabel = "DIR", description = "the sweep's directory: results, traces, report")
    private Path out;

    @Option(names = "--jobs", paramLabel = "N", description = "runs at once (default: the machine's cores)")
    private Integer jobsOption;

    private int jobs;

    @Option(names = "--keep-traces", paramLabel = "WHICH", defaultValue = "failed",
            description = "keep the traces of 'all' runs, of 'failed' ones (goal missed, a violation, a program stopped; "
                    + "the default) or 'none', in DIR/traces")
    private KeepTraces keep;

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws Exception {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        if (sweepFile == null) {
            err.println("starl sweep: give a sweep file (starl sweep SWEEP.json -o DIR), or 'report' or 'query'");
            return StarlCommand.EXIT_USAGE;
        }
        if (this.out == null) {
            err.println("starl sweep: -o DIR is needed: the directory the results go to");
            return StarlCommand.EXIT_USAGE;
        }
        jobs = jobsOption != null ? jobsOption : Runtime.getRuntime().availableProcessors();
        if (jobs < 1) {
            err.println("starl sweep: --jobs must be at least 1, not " + jobs);
            return StarlCommand.EXIT_USAGE;
        }
        MissingInputFile.check(sweepFile);
        Headless.ensure();
        long startNanos = WallClock.monotonicNanos();
        Sweep sweep;
        LocalSweep.Summary summary;
        try {
            err.println("sweep: loading " + sweepFile + " and checking every run's scenario");
            err.flush();
            sweep = new SweepLoader().load(sweepFile);
            err.println("sweep: " + Counted.of(sweep.runs().size(), "run") + "; compiling the programs");
            err.flush();
            LocalSweep local = new LocalSweep(sweep, this.out, jobs, keep);
            try (SweepProgress progress = new SweepProgress(err, System.console() != null);
                 CtrlC ctrlC = CtrlC.onSignal(local::cancel, "starl-sweep-interrupt")) {
                summary = local.run(progress);
                progress.close();
                print(out, sweep, summary, (WallClock.monotonicNanos() - startNanos) / 1e9);
                out.flush();
                if (summary.cancelled()) {
                    return StarlCommand.EXIT_INTERRUPTED;
                }
            }
        } catch (SweepException e) {
            err.println(e.getMessage());
            return StarlCommand.EXIT_BAD_INPUT;
        }
        return StarlCommand.EXIT_OK;
    }

    private void print(PrintWriter out, Sweep sweep, LocalSweep.Summary summary, double wallS) {
        out.printf(Locale.ROOT, "sweep %s: %s, %d ran now in %.1f s on %s%s; %s%n", sweep.name(),
                Counted.of(summary.runs(), "run"), summary.ran(), wallS, Counted.of(jobs, "job"),
                summary.skipped() > 0 ? " (" + summary.skipped() + " done before)" : "",
                summary.cancelled() ? "interrupted: a rerun does the rest"
                        : summary.failed() == 0 ? "none failed"
                        : Counted.of(summary.failed(), "failed run") + " (goal missed, a violation or a program stopped)");
        out.println("results: " + this.out.resolve(ResultsTable.DATABASE) + (summary.cancelled() ? ""
                : ", " + this.out.resolve(ResultsTable.PARQUET)));
        if (keep != KeepTraces.none) {
            out.println("traces (" + keep + "): " + this.out.resolve(LocalSweep.TRACES));
        }
        out.println("next: starl sweep report " + this.out);
    }
}
