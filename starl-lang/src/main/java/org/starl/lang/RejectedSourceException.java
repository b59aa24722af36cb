package org.starl.lang;

import java.io.IOException;
import org.starl.lang.diag.Diagnostic;

/**
 * A source file that the compiler refuses to read: larger than a source may be, or not UTF-8
 * text. Carries the diagnostic that says why and where (for bytes that are not UTF-8, the
 * line and column of the first of them), to be shown as any other diagnostic.
 */
public final class RejectedSourceException extends IOException {
    private static final long serialVersionUID = 1L;
    private final transient Diagnostic diagnostic;

    RejectedSourceException(Diagnostic diagnostic) {
        super(diagnostic.headline());
        this.diagnostic = diagnostic;
    }

    /** Why the file was refused, located in it. */
    public Diagnostic diagnostic() {
        return diagnostic;
    }
}
