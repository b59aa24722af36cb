package org.starl.lang.diag;

/**
 * How the stages report diagnostics about one source: builds each diagnostic from the
 * catalogue and passes it to the listener, counting the errors so that the pipeline knows
 * whether to go on.
 */
public final class Reporter {
    private final SourceFile source;
    private final DiagnosticListener listener;
    private int errors;
    private int warnings;

    /** A reporter for {@code source} that sends every diagnostic to {@code listener}. */
    public Reporter(SourceFile source, DiagnosticListener listener) {
        this.source = source;
        this.listener = listener;
    }

    /** The source being compiled. */
    public SourceFile source() {
        return source;
    }

    /** Reports {@code code} at {@code span}, its template filled with {@code args}. */
    public void report(DiagnosticCode code, Span span, Object... args) {
        if (code.severity() == Severity.ERROR) {
            errors++;
        } else {
            warnings++;
        }
        listener.report(new Diagnostic(code, source, span, code.format(args)));
    }

    /** Errors reported so far. */
    public int errorCount() {
        return errors;
    }

    /** Warnings reported so far. */
    public int warningCount() {
        return warnings;
    }

    /** True once any error was reported. */
    public boolean hasErrors() {
        return errors > 0;
    }
}
