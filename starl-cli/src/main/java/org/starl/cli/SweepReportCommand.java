package org.starl.cli;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import org.starl.sweep.ResultsException;
import org.starl.sweep.ResultsSource;
import org.starl.sweep.report.SweepReport;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Parameters;

/** {@code starl sweep report DIR}: the sweep's report.md and its figures, from a local sweep's database or a cluster's Parquet. */
@Command(name = "report", mixinStandardHelpOptions = true,
        description = {"Write DIR/report.md and DIR/figures/ from a sweep's results (docs/sweeps.md).",
            "Reads DIR/results.duckdb, or where there is none DIR/runs.parquet (a file or a cluster's part files)."},
        exitCodeListHeading = "%nExit codes:%n",
        exitCodeList = {"0:the report is written", "64:a bad option",
            "65:DIR holds no sweep's results table, or one that lacks columns",
            "66:DIR does not exist", "73:the report or a figure cannot be written"})
final class SweepReportCommand implements Callable<Integer> {
    @Parameters(paramLabel = "DIR", description = "a sweep's directory (starl sweep -o DIR, or a Spark job's output)")
    private Path dir;

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() {
        Headless.ensure();
        try (ResultsSource source = ResultsSource.open(dir)) {
            List<Path> written = SweepReport.write(source, dir);
            spec.commandLine().getOut().println("report: " + written.get(0) + " (" + (written.size() - 1)
                    + " figures in " + dir.resolve(SweepReport.FIGURES) + "), from " + source.origin());
            return StarlCommand.EXIT_OK;
        } catch (ResultsException e) {
            return SweepQueryCommand.refused(spec, e);
        } catch (IOException e) {
            throw CannotCreateOutput.writing(dir.resolve(SweepReport.REPORT), e);
        }
    }
}
