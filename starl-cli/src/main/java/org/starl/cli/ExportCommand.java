package org.starl.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Map;
import java.util.concurrent.Callable;
import org.starl.sim.export.TraceExport;
import org.starl.sim.text.Counted;
import org.starl.sim.trace.TraceFormatException;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine;

/** {@code starl export TRACE.jsonl -o DIR}: a trace as CSV tables. */
@Command(name = "export", mixinStandardHelpOptions = true,
        description = {"Write a trace as CSV tables, one per kind of event, for pandas, R or a spreadsheet.",
            "The tables: robots, run, positions, flags, calls, plans, giveups, blocks, shared, variables, logs, contacts, "
                + "stops and faults (.csv). Every table is written, with its header row, even when it has no rows."},
        footerHeading = "%nExamples:%n",
        footer = {"  starl export race.jsonl -o race-tables"},
        exitCodeListHeading = "%nExit codes:%n",
        exitCodeList = {"0:written (a trace without its end line is exported as far as it goes, with a warning)",
            "64:a bad option",
            "65:the trace cannot be read (the message names the file and line)",
            "66:the trace does not exist or cannot be read",
            "73:the directory or a table cannot be written"})
final class ExportCommand implements Callable<Integer> {

    @Parameters(paramLabel = "TRACE.jsonl", description = "a trace written by starl sim or starl run")
    private Path traceFile;

    @Option(names = {"-o", "--output"}, paramLabel = "DIR", required = true,
            description = "the directory of the tables (made if missing; tables of the same names are replaced)")
    private Path output;

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() {
        TraceExport.Summary summary;
        PrintWriter err = spec.commandLine().getErr();
        try {
            summary = new TraceExport().export(MissingInputFile.check(traceFile), CannotCreateOutput.directory(output));
        } catch (TraceFormatException e) {
            err.println(e.getMessage());
            return StarlCommand.EXIT_BAD_INPUT;
        } catch (IOException e) {
            throw CannotCreateOutput.writing(output, e);
        }
        String incomplete = summary.completeness().problem(traceFile.toString());
        if (incomplete != null) {
            err.println(spec.qualifiedName() + ": warning: " + incomplete);
            err.flush();
        }
        PrintWriter out = spec.commandLine().getOut();
        for (Map.Entry<Path, Long> table : summary.rowsByFile().entrySet()) {
            out.println("export: " + table.getKey() + " (" + Counted.of(table.getValue(), "row") + ")");
        }
        out.flush();
        return 0;
    }
}
