package org.starl.lang.diag;

/**
 * One message of the compiler about a source: its catalogue entry, where it points and the
 * message with its arguments filled in.
 */
public record Diagnostic(DiagnosticCode code, SourceFile source, Span span, String message) {

    /** The diagnostic's severity, from the catalogue. */
    public Severity severity() {
        return code.severity();
    }

    /** 1-based line. */
    public int line() {
        return span.line();
    }

    /** 1-based column. */
    public int column() {
        return span.column();
    }

    /** True for an error. */
    public boolean isError() {
        return code.severity() == Severity.ERROR;
    }

    /**
     * The first line of the GNU form, with the code after the severity:
     * {@code formation.starl:12:9: error[N01]: 'tagret' is not declared}.
     */
    public String headline() {
        return source.name() + ":" + span.line() + ":" + span.column() + ": " + severity().label() + "[" + code.code()
                + "]: " + message;
    }

    /** Lines longer than this are shown as a window round the column, so that one huge line is not printed whole. */
    static final int MAX_SHOWN_LINE = 200;
    private static final int SHOWN_BEFORE_COLUMN = 60;
    private static final String ELLIPSIS = "...";

    /**
     * The GNU form: the headline, then the source line, then a caret under the offending token
     * ({@code ^} at its first character, {@code ~} under the rest). A line longer than
     * {@value #MAX_SHOWN_LINE} characters is cut to that many round the column, with
     * {@code ...} where it was cut. Ends without a line break.
     */
    public String format() {
        String line = source.line(span.line());
        int column = span.column();
        String text = line;
        int caretAt = column - 1;
        if (line.length() > MAX_SHOWN_LINE) {
            int start = Math.max(0, Math.min(column - 1 - SHOWN_BEFORE_COLUMN, line.length() - MAX_SHOWN_LINE));
            int end = Math.min(line.length(), start + MAX_SHOWN_LINE);
            String head = start > 0 ? ELLIPSIS : "";
            text = head + line.substring(start, end) + (end < line.length() ? ELLIPSIS : "");
            caretAt = head.length() + column - 1 - start;
        }
        StringBuilder caret = new StringBuilder();
        for (int i = 0; i < caretAt; i++) {
            // Keep tabs so that the caret lines up however the terminal shows them.
            caret.append(i < text.length() && text.charAt(i) == '\t' ? '\t' : ' ');
        }
        caret.append('^');
        int rest = Math.min(span.length(), Math.max(1, text.length() - caretAt)) - 1;
        caret.append("~".repeat(Math.max(0, rest)));
        return headline() + System.lineSeparator() + text + System.lineSeparator() + caret;
    }

    @Override
    public String toString() {
        return headline();
    }
}
