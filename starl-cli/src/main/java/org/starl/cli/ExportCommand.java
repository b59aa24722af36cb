package org.starl.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Map;
import java.util.concurrent.Callable;
import org.starl.sim.check.TraceFormatException;
import org.starl.sim.export.TraceExport;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** {@code starl export TRACE.jsonl -o DIR}: a trace as CSV tables. */
@Command(name = "export", mixinStandardHelpOptions = true,
        description = {"Write a trace as CSV tables, one per kind of event, for pandas, R or a spreadsheet: "
                + "robots, run, positions, flags, calls, plans, giveups, blocks, shared, logs, contacts, stops "
                + "and faults (.csv). Every table is written, with its header row, even when it has no rows.",
                "Example: starl export race.jsonl -o race-tables",
                "Exit status: 0 written; 64 a bad option; 65 the trace cannot be read; 73 the tables cannot be written."})
final class ExportCommand implements Callable<Integer> {
    /** The tables cannot be written (sysexits' EX_CANTCREAT). */
    static final int EXIT_CANNOT_WRITE = 73;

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
        try {
            summary = new TraceExport().export(traceFile, output);
        } catch (TraceFormatException e) {
            spec.commandLine().getErr().println(e.getMessage());
            return StarlCommand.EXIT_BAD_INPUT;
        } catch (IOException e) {
            spec.commandLine().getErr().println("starl export: cannot write the tables in " + output + ": " + e);
            return EXIT_CANNOT_WRITE;
        }
        PrintWriter out = spec.commandLine().getOut();
        for (Map.Entry<Path, Long> table : summary.rowsByFile().entrySet()) {
            long rows = table.getValue();
            out.println("export: " + table.getKey() + " (" + rows + (rows == 1 ? " row)" : " rows)"));
        }
        out.flush();
        return 0;
    }
}
