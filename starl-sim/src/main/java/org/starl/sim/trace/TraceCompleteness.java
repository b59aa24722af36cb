package org.starl.sim.trace;

/**
 * Whether a trace ends with its {@code end} line. A trace without one is a run that did not
 * finish writing it (killed, or the disk filled): {@code starl check} refuses it unless told to
 * accept it, {@code plot}, {@code replay} and {@code export} warn.
 *
 * @param complete true if the trace has its {@code end} line
 * @param lastLine the number of the trace's last line that is not blank
 */
public record TraceCompleteness(boolean complete, long lastLine) {

    /** What is wrong, located at the last line: {@code t.jsonl:57: the trace has no end line ...}; null if complete. */
    public String problem(String file) {
        return complete ? null : file + ":" + lastLine + ": the trace stops here without its end line: the run did "
                + "not finish writing it (it was killed, or the disk filled), so what follows this line is missing";
    }
}
