package org.starl.lang.diag;

/** Receives the diagnostics of a compilation as the stages report them. */
@FunctionalInterface
public interface DiagnosticListener {

    /** One diagnostic, in the order the compiler found it. */
    void report(Diagnostic diagnostic);
}
