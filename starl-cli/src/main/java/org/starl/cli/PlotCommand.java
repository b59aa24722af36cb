package org.starl.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import org.starl.sim.check.TraceFormatException;
import org.starl.sim.plot.TracePlots;
import org.starl.sim.trace.RecordedRun;
import org.starl.sim.trace.RecordedRunReader;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** {@code starl plot TRACE.jsonl -o DIR}: the figures of a trace as PNGs. */
@Command(name = "plot", mixinStandardHelpOptions = true,
        description = "Write the figures of a trace as PNGs: trajectories.png (the plane, with obstacles, way-points "
                + "and the doReachAvoid calls), positions.png (x and y against time) and flags.png.")
final class PlotCommand implements Callable<Integer> {

    @Parameters(paramLabel = "TRACE.jsonl", description = "a trace written by starl sim or starl run")
    private Path traceFile;

    @Option(names = {"-o", "--output"}, paramLabel = "DIR", required = true, description = "the directory of the PNGs")
    private Path output;

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        RecordedRun run;
        try {
            run = new RecordedRunReader().read(traceFile);
        } catch (TraceFormatException e) {
            spec.commandLine().getErr().println(e.getMessage());
            return StarlCommand.EXIT_BAD_INPUT;
        }
        write(run, output, spec.commandLine().getOut());
        return 0;
    }

    /** Writes the figures of {@code run} without a display, and names them on {@code out}. */
    static void write(RecordedRun run, Path dir, PrintWriter out) throws IOException {
        Headless.ensure();
        for (Path file : TracePlots.writeAll(run, dir)) {
            out.println("plot: " + file);
        }
        out.flush();
    }
}
