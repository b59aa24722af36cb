package org.starl.sim.check;

import java.nio.file.Path;
import java.util.List;
import org.starl.sim.trace.TraceFormatException;

/**
 * D1–A1 and the robots' overlaps as test assertions: {@code TraceAssertions.assertSemantics(trace)}
 * and {@code TraceAssertions.assertNoOverlapOver(trace, 10)} in a JUnit test.
 */
public final class TraceAssertions {
    private TraceAssertions() {
    }

    /** Fails with every violation listed if the trace in {@code file} breaks D1, D2, F1, F2 or A1. */
    public static void assertSemantics(Path file) {
        try {
            assertSemantics(Trace.read(file));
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

    /**
     * Fails, listing them, if two robots of the trace in {@code file} ever overlapped by more
     * than {@code mm} millimetres ({@link RobotGaps}: from the recorded fixes, so the sensor
     * noise is in the figure; 0 forbids any overlap).
     */
    public static void assertNoOverlapOver(Path file, double mm) {
        try {
            assertNoOverlapOver(Trace.read(file), mm);
        } catch (TraceFormatException e) {
            throw new AssertionError(e.getMessage(), e);
        }
    }

    /** Fails, listing them, if two robots of {@code trace} ever overlapped by more than {@code mm} millimetres. */
    public static void assertNoOverlapOver(Trace trace, double mm) {
        if (!(mm >= 0)) {
            throw new IllegalArgumentException("the overlap allowed must be a number of millimetres >= 0, not " + mm);
        }
        List<GapReport.Overlap> deeper = RobotGaps.measure(trace).deeperThan(mm);
        if (!deeper.isEmpty()) {
            StringBuilder message = new StringBuilder(deeper.size() + " overlap(s) deeper than " + mm
                    + " mm between robots in the trace of " + trace.scenario() + " (from the recorded fixes):");
            for (GapReport.Overlap overlap : deeper) {
                message.append("\n  ").append(overlap);
            }
            throw new AssertionError(message.toString());
        }
    }
}
