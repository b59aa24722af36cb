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

    /** The first line of the GNU form: {@code formation.starl:12:9: error: 'tagret' is not declared}. */
    public String headline() {
        return source.name() + ":" + span.line() + ":" + span.column() + ": " + severity().label() + ": " + message;
    }

    /**
     * The GNU form: the headline, then the source line, then a caret under the offending token
     * ({@code ^} at its first character, {@code ~} under the rest). Ends without a line break.
     */
    public String format() {
        String text = source.line(span.line());
        StringBuilder caret = new StringBuilder();
        int column = span.column();
        for (int i = 0; i < column - 1; i++) {
            // Keep tabs so that the caret lines up however the terminal shows them.
            caret.append(i < text.length() && text.charAt(i) == '\t' ? '\t' : ' ');
        }
        caret.append('^');
        int rest = Math.min(span.length(), Math.max(1, text.length() - column + 1)) - 1;
        caret.append("~".repeat(Math.max(0, rest)));
        return headline() + System.lineSeparator() + text + System.lineSeparator() + caret;
    }

    @Override
    public String toString() {
        return headline();
    }
}
