package org.starl.lang.diag;

/** How bad a diagnostic is. Only errors stop the compiler. */
public enum Severity {
    /** The program cannot be compiled. */
    ERROR,
    /** Legal, but probably not what was meant. */
    WARNING;

    /** The word GNU-style messages use: {@code error}, {@code warning}. */
    public String label() {
        return name().toLowerCase(java.util.Locale.ROOT);
    }
}
