package org.starl.sim.check;

/** A trace that cannot be read: the message names the file and the line. */
public final class TraceFormatException extends Exception {
    private static final long serialVersionUID = 1L;

    /** An error at {@code line} (1-based; 0 for the file as a whole). */
    public TraceFormatException(String file, long line, String message) {
        super(file + (line > 0 ? ":" + line : "") + ": " + message);
    }
}
