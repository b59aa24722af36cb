package org.starl.cli;

import java.nio.file.Path;
import java.util.concurrent.Callable;
import org.starl.sweep.ResultsException;
import org.starl.sweep.ResultsSource;
import org.starl.sweep.report.SweepQuery;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** {@code starl sweep query DIR SQL}: one SQL query over a sweep's table {@code runs}, printed as a text table. */
@Command(name = "query", mixinStandardHelpOptions = true,
        description = {"Print the result of one SQL query over a sweep's table 'runs' (DuckDB's SQL; docs/sweeps.md).",
            "The table is read-only: the query cannot change the results."},
        footerHeading = "%nExamples:%n",
        footer = {"  starl sweep query out/tour \"SELECT network_loss, avg(CASE WHEN goal_met THEN 1 ELSE 0 END) "
                + "FROM runs GROUP BY 1 ORDER BY 1\""},
        exitCodeListHeading = "%nExit codes:%n",
        exitCodeList = {"0:the query ran", "64:a bad option",
            "65:DIR holds no sweep's results table, or the query is refused (the database's message)",
            "66:DIR does not exist"})
final class SweepQueryCommand implements Callable<Integer> {
    @Parameters(index = "0", paramLabel = "DIR", description = "a sweep's directory")
    private Path dir;

    @Parameters(index = "1", paramLabel = "SQL", description = "the query, e.g. \"SELECT * FROM runs WHERE NOT goal_met\"")
    private String sql;

    @Option(names = "--max-rows", paramLabel = "N", defaultValue = "100",
            description = "print at most N rows, then how many more there are (default: ${DEFAULT-VALUE})")
    private int maxRows;

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() {
        if (maxRows < 1) {
            spec.commandLine().getErr().println("starl sweep query: --max-rows must be at least 1, not " + maxRows);
            return StarlCommand.EXIT_USAGE;
        }
        try (ResultsSource source = ResultsSource.open(dir)) {
            spec.commandLine().getOut().print(SweepQuery.run(source, sql, maxRows));
            spec.commandLine().getOut().flush();
            return StarlCommand.EXIT_OK;
        } catch (ResultsException e) {
            return refused(spec, e);
        }
    }

    /** A results directory that cannot be read or a query that is refused, as its message and exit code. */
    static int refused(CommandLine.Model.CommandSpec spec, ResultsException e) {
        spec.commandLine().getErr().println(e.getMessage());
        return e.kind() == ResultsException.Kind.NOT_FOUND ? StarlCommand.EXIT_NO_INPUT : StarlCommand.EXIT_BAD_INPUT;
    }
}
