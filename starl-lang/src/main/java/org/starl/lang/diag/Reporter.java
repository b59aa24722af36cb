package org.starl.lang.diag;

import java.util.function.Supplier;

/**
 * How the stages report diagnostics about one source: builds each diagnostic from the
 * catalogue and passes it to the listener, counting the errors so that the pipeline knows
 * whether to go on. Only the first {@value #MAX_REPORTED} diagnostics reach the listener: a
 * file of garbage would otherwise bury the first, useful ones under a flood; the rest are
 * counted.
 */
public final class Reporter {
    /** How many diagnostics of one compilation reach the listener. */
    public static final int MAX_REPORTED = 100;

    private final SourceFile source;
    private final DiagnosticListener listener;
    private int errors;
    private int warnings;
    private int unreported;

    /** A reporter for {@code source} that sends every diagnostic to {@code listener}. */
    public Reporter(SourceFile source, DiagnosticListener listener) {
        this.source = source;
        this.listener = listener;
    }

    /** The source being compiled. */
    public SourceFile source() {
        return source;
    }

    /**
     * Reports {@code code} at {@code span}, its template filled with {@code args}; past the
     * first {@value #MAX_REPORTED} diagnostics, only counts it.
     */
    public void report(DiagnosticCode code, Span span, Object... args) {
        reportSuggesting(code, span, null, args);
    }

    /**
     * Reports {@code code} as {@link #report} does, its message ending in
     * {@code ; did you mean 'name'?} if {@code nearest} gives a name. {@code nearest} is asked
     * only for a diagnostic that reaches the listener, so that a flood of errors past the first
     * {@value #MAX_REPORTED} costs no search; it may be null, or give null for no suggestion.
     */
    public void reportSuggesting(DiagnosticCode code, Span span, Supplier<String> nearest, Object... args) {
        if (code.severity() == Severity.ERROR) {
            errors++;
        } else {
            warnings++;
        }
        if (errors + warnings > MAX_REPORTED) {
            unreported++;
            return;
        }
        String message = code.format(args) + NearestName.didYouMean(nearest == null ? null : nearest.get());
        listener.report(new Diagnostic(code, source, span, message));
    }

    /** Diagnostics counted but not passed to the listener, past the first {@value #MAX_REPORTED}. */
    public int unreportedCount() {
        return unreported;
    }

    /** Errors reported so far, passed on or not. */
    public int errorCount() {
        return errors;
    }

    /** Warnings reported so far, passed on or not. */
    public int warningCount() {
        return warnings;
    }

    /** True once any error was reported. */
    public boolean hasErrors() {
        return errors > 0;
    }
}
