package org.starl.sweep;

/**
 * A sweep's results that cannot be read or queried: the message says what and where (the
 * directory or file, the missing columns, or DuckDB's own words for a bad query), ready to
 * print as it is; the {@link #kind()} tells a command which exit code to give.
 */
public final class ResultsException extends Exception {
    private static final long serialVersionUID = 1L;

    /** What went wrong. */
    public enum Kind {
        /** The directory, or every table it could hold, does not exist. */
        NOT_FOUND,
        /** The table exists but cannot be read, or lacks columns the results table has. */
        INVALID,
        /** A query against a readable table failed. */
        QUERY
    }

    private final Kind kind;

    /** An error of {@code kind} with this message. */
    public ResultsException(Kind kind, String message) {
        super(message);
        this.kind = kind;
    }

    /** What went wrong. */
    public Kind kind() {
        return kind;
    }
}
