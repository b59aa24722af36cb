package org.starl.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import org.starl.sim.trace.RecordedRun;
import org.starl.sim.trace.TraceFormatException;

/** How {@code plot} and {@code replay} read a trace: an input file that must exist, and a warning if it has no end line. */
final class RecordedRuns {
    private RecordedRuns() {
    }

    /**
     * Reads {@code file}; a trace without its end line is read as far as it goes, with a warning
     * on {@code err} naming its last line.
     *
     * @throws MissingInputFile    if the file does not exist or cannot be read
     * @throws TraceFormatException if it is not a trace
     */
    static RecordedRun read(Path file, PrintWriter err, String command) throws TraceFormatException {
        RecordedRun run = RecordedRun.read(MissingInputFile.check(file));
        String incomplete = run.completeness().problem(file.toString());
        if (incomplete != null) {
            err.println(command + ": warning: " + incomplete);
            err.flush();
        }
        return run;
    }
}
