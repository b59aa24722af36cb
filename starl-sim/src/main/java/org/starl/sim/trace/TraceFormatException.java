package org.starl.sim.trace;

/** A trace that cannot be read: the message names the file, the line and, where known, the column. */
public final class TraceFormatException extends Exception {
    private static final long serialVersionUID = 1L;

    /** An error at {@code line} (1-based; 0 for the file as a whole). */
    public TraceFormatException(String file, long line, String message) {
        this(file, line, 0, message);
    }

    /** An error at {@code line} and {@code column} (both 1-based; 0 when unknown). */
    public TraceFormatException(String file, long line, int column, String message) {
        super(file + (line > 0 ? ":" + line + (column > 0 ? ":" + column : "") : "") + ": " + message);
    }
}
