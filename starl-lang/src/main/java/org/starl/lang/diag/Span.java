package org.starl.lang.diag;

/**
 * Where a piece of source is: its first character's line and column (both 1-based) and its
 * length in characters on that line (at least 1, for the caret).
 */
public record Span(int line, int column, int length) {

    /** A span for something the source does not contain, such as an empty file. */
    public static final Span NONE = new Span(1, 1, 1);

    /** Checks the ranges. */
    public Span {
        if (line < 1 || column < 1) {
            throw new IllegalArgumentException("line and column are 1-based: " + line + ":" + column);
        }
        length = Math.max(1, length);
    }
}
