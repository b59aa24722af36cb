package org.starl.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import org.starl.sim.plot.TracePlots;
import org.starl.sim.plot.VariablePlots;
import org.starl.sim.trace.RecordedRun;
import org.starl.sim.trace.TraceFormatException;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine;

/** {@code starl plot TRACE.jsonl -o DIR}: the figures of a trace as PNGs. */
@Command(name = "plot", mixinStandardHelpOptions = true,
        description = {"Write the figures of a trace as PNGs.",
            "trajectories.png (the plane, with obstacles, way-points and the doReachAvoid calls), positions.png "
                + "(x and y against time), flags.png, heights.png (z against time) when an aerial robot flew, and "
                + "with --var a figure of each recorded variable against time."},
        footerHeading = "%nExamples:%n",
        footer = {"  starl plot out/tour.jsonl -o out/plots",
            "  starl plot out/tour.jsonl -o out/plots --var loc,leg"},
        exitCodeListHeading = "%nExit codes:%n",
        exitCodeList = {"0:written (a trace without its end line is drawn as far as it goes, with a warning)",
            "64:a bad option, or --var names a variable the trace does not record or that has no axis",
            "65:the trace cannot be read",
            "66:the trace does not exist or cannot be read",
            "73:the directory or a figure cannot be written"})
final class PlotCommand implements Callable<Integer> {

    @Parameters(paramLabel = "TRACE.jsonl", description = "a trace written by starl sim or starl run")
    private Path traceFile;

    @Option(names = {"-o", "--output"}, paramLabel = "DIR", required = true,
            description = "the directory of the PNGs (made if missing; figures of the same names are replaced)")
    private Path output;

    @Option(names = "--var", paramLabel = "NAME", split = ",",
            description = "also draw these recorded variables against time, one figure each (var-NAME.png)")
    private List<String> variables = List.of();

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() {
        RecordedRun run;
        try {
            run = RecordedRuns.read(traceFile, spec.commandLine().getErr(), spec.qualifiedName());
        } catch (TraceFormatException e) {
            spec.commandLine().getErr().println(e.getMessage());
            return StarlCommand.EXIT_BAD_INPUT;
        }
        List<String> recorded = VariablePlots.recordedVariables(run);
        for (String name : variables) {
            String problem = null;
            if (!name.matches("[A-Za-z_][A-Za-z0-9_]*")) {
                // The name is also the figure's file name.
                problem = "not the name of a program variable (a letter or _, then letters, digits and _)";
            } else if (!recorded.contains(name)) {
                problem = traceFile + " records no variable " + name + "; " + (recorded.isEmpty()
                        ? "it records none (name them in the scenario's record or with starl sim --record)"
                        : "it records " + String.join(", ", recorded));
            } else {
                try {
                    VariablePlots.variable(run, name);
                } catch (IllegalArgumentException e) {
                    problem = e.getMessage();
                }
            }
            if (problem != null) {
                spec.commandLine().getErr().println(spec.qualifiedName() + ": --var " + name + ": " + problem);
                return StarlCommand.EXIT_USAGE;
            }
        }
        write(run, output, spec.commandLine().getOut());
        if (!variables.isEmpty()) {
            try {
                for (Path file : VariablePlots.writeVariables(run, variables, CannotCreateOutput.directory(output))) {
                    spec.commandLine().getOut().println("plot: " + file);
                }
            } catch (IOException e) {
                throw CannotCreateOutput.writing(output, e);
            }
            spec.commandLine().getOut().flush();
        }
        return 0;
    }

    /**
     * Writes the figures of {@code run} into {@code dir} (made if missing) without a display, and
     * names them on {@code out}.
     *
     * @throws CannotCreateOutput if the directory or a figure cannot be written
     */
    static void write(RecordedRun run, Path dir, PrintWriter out) {
        Headless.ensure();
        try {
            for (Path file : TracePlots.writeAll(run, CannotCreateOutput.directory(dir))) {
                out.println("plot: " + file);
            }
        } catch (IOException e) {
            throw CannotCreateOutput.writing(dir, e);
        }
        out.flush();
    }
}
