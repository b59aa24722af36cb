package org.starl.sim.check;

import java.nio.file.Path;
import java.util.List;

/** D1–A1 as a test assertion: {@code TraceAssertions.assertSemantics(trace)} in a JUnit test. */
public final class TraceAssertions {
    private TraceAssertions() {
    }

    /** Fails with every violation listed if the trace in {@code file} breaks D1, D2, F1, F2 or A1. */
    public static void assertSemantics(Path file) {
        try {
            assertSemantics(new TraceReader().read(file));
        } catch (TraceFormatException e) {
            throw new AssertionError(e.getMessage(), e);
        }
    }

    /** Fails with every violation listed if {@code trace} breaks D1, D2, F1, F2 or A1. */
    public static void assertSemantics(Trace trace) {
        List<Violation> violations = new SemanticsChecker().check(trace);
        if (!violations.isEmpty()) {
            StringBuilder message = new StringBuilder(violations.size() + " violation(s) of the semantics in the trace of "
                    + trace.scenario() + ":");
            for (Violation violation : violations) {
                message.append("\n  ").append(violation);
            }
            throw new AssertionError(message.toString());
        }
    }
}
