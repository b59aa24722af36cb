package org.starl.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.starl.sim.check.GapReport;
import org.starl.sim.check.RobotGaps;
import org.starl.sim.check.SemanticsChecker;
import org.starl.sim.check.Trace;
import org.starl.sim.check.Violation;
import org.starl.sim.text.Counted;
import org.starl.sim.trace.TraceFormatException;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine;

/**
 * {@code starl check TRACE.jsonl}: D1, D2, F1, F2 and A1 on a trace, then how close the robots
 * came to each other: the smallest gap and the overlaps ({@link RobotGaps}). Exit 0 if all holds,
 * 1 on a violation or (with {@code --max-overlap}) a deeper overlap, 64 on a bad option, 65 if
 * the trace cannot be read or (unless {@code --allow-incomplete}) has no end line, 66 if it does
 * not exist.
 */
@Command(name = "check", mixinStandardHelpOptions = true,
        description = {"Check D1, D2, F1, F2 and A1 on a trace, and how close the robots came.",
            "After the properties, the smallest gap between two robots and every overlap (from the recorded position "
                + "fixes, sensor noise included)."},
        footerHeading = "%nExamples:%n",
        footer = {"  starl check out/tour.jsonl",
            "  starl check out/swap.jsonl --max-overlap 5 --json"},
        exitCodeListHeading = "%nExit codes:%n",
        exitCodeList = {"0:all holds",
            "1:a property is violated, or an overlap is deeper than --max-overlap",
            "64:a bad option",
            "65:the trace cannot be read, or it has no end line (unless --allow-incomplete)",
            "66:the trace does not exist or cannot be read"})
final class CheckCommand implements Callable<Integer> {
    /** Overlaps listed in the text report; the rest are counted. */
    static final int OVERLAPS_LISTED = 20;

    @Parameters(paramLabel = "TRACE.jsonl", description = "a trace written by starl sim or starl run")
    private Path traceFile;

    @Option(names = "--json", description = "print the result as one JSON object")
    private boolean json;

    @Option(names = "--slack", paramLabel = "S", defaultValue = "0.5",
            description = "judge D2 and F2 only where S seconds remain after the dwell time (default: ${DEFAULT-VALUE})")
    private double slackS;

    @Option(names = "--max-overlap", paramLabel = "MM",
            description = "fail (exit 1) if two robots overlap by more than MM millimetres (default: overlaps are "
                    + "reported, not failures)")
    private Double maxOverlapMm;

    @Option(names = "--allow-incomplete",
            description = "check a trace without its end line (a run that was killed) as far as it goes, with a warning")
    private boolean allowIncomplete;

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() {
        PrintWriter out = spec.commandLine().getOut();
        if (!(slackS >= 0)) {
            spec.commandLine().getErr().println("starl check: --slack must not be negative");
            return StarlCommand.EXIT_USAGE;
        }
        if (maxOverlapMm != null && !(maxOverlapMm >= 0)) {
            spec.commandLine().getErr().println("starl check: --max-overlap must be a number of millimetres >= 0, not "
                    + maxOverlapMm);
            return StarlCommand.EXIT_USAGE;
        }
        Trace trace;
        try {
            trace = Trace.read(MissingInputFile.check(traceFile));
        } catch (TraceFormatException e) {
            spec.commandLine().getErr().println(e.getMessage());
            return StarlCommand.EXIT_BAD_INPUT;
        }
        String incomplete = trace.completeness().problem(traceFile.toString());
        if (incomplete != null) {
            PrintWriter err = spec.commandLine().getErr();
            if (!allowIncomplete) {
                err.println(incomplete + "; --allow-incomplete checks what there is");
                return StarlCommand.EXIT_BAD_INPUT;
            }
            err.println("starl check: warning: " + incomplete);
            err.flush();
        }
        List<Violation> violations = new SemanticsChecker(slackS).check(trace);
        GapReport gaps = RobotGaps.measure(trace);
        List<GapReport.Overlap> tooDeep = maxOverlapMm == null ? List.of() : gaps.deeperThan(maxOverlapMm);
        boolean ok = violations.isEmpty() && tooDeep.isEmpty();
        if (json) {
            printJson(out, trace, violations, gaps, ok);
        } else {
            for (Violation violation : violations) {
                out.println(violation);
            }
            out.printf(Locale.ROOT, "%s: %s, %.1f s%s: %s%n", trace.scenario(), Counted.of(trace.robots().size(), "robot"),
                    trace.endS(), trace.completeness().complete() ? "" : " (incomplete)",
                    violations.isEmpty() ? "D1, D2, F1, F2 and A1 hold" : Counted.of(violations.size(), "violation"));
            printGaps(out, gaps, tooDeep);
        }
        out.flush();
        return ok ? 0 : 1;
    }

    private void printGaps(PrintWriter out, GapReport gaps, List<GapReport.Overlap> tooDeep) {
        out.println("smallest gap between robots (from the recorded fixes, sensor noise included): "
                + (gaps.closest() == null ? "none, fewer than two robots have positions" : gaps.closest()));
        List<GapReport.Overlap> overlaps = gaps.overlaps();
        if (overlaps.isEmpty()) {
            out.println("overlaps (gap < 0): none");
        } else {
            List<GapReport.Overlap> listed = gaps.deepest(OVERLAPS_LISTED);
            out.printf(Locale.ROOT, "overlaps (gap < 0): %d, deepest %.3f mm%s%n", overlaps.size(),
                    gaps.deepestOverlapMm(), overlaps.size() > listed.size() ? "; the " + listed.size() + " deepest:" : ":");
            for (GapReport.Overlap overlap : listed) {
                out.println("  " + overlap);
            }
            if (overlaps.size() > listed.size()) {
                out.printf(Locale.ROOT, "  and %d more%n", overlaps.size() - listed.size());
            }
        }
        if (maxOverlapMm != null) {
            out.printf(Locale.ROOT, "--max-overlap %s mm: %s%n", number(maxOverlapMm), tooDeep.isEmpty()
                    ? "no overlap is deeper" : Counted.of(tooDeep.size(), "overlap") + " deeper: fail");
        }
    }

    private void printJson(PrintWriter out, Trace trace, List<Violation> violations, GapReport gaps, boolean ok) {
        StringBuilder text = new StringBuilder("{\"scenario\":").append(quote(trace.scenario()))
                .append(",\"robots\":").append(trace.robots().size())
                .append(",\"complete\":").append(trace.completeness().complete())
                .append(",\"ok\":").append(ok).append(",\"violations\":[");
        for (int i = 0; i < violations.size(); i++) {
            Violation v = violations.get(i);
            text.append(i == 0 ? "" : ",").append("{\"robot\":").append(v.robot()).append(",\"property\":")
                    .append(quote(v.property())).append(",\"t\":").append(v.t()).append(",\"why\":")
                    .append(quote(v.why())).append('}');
        }
        text.append("],\"smallestGap\":");
        GapReport.Closest closest = gaps.closest();
        if (closest == null) {
            text.append("null");
        } else {
            text.append("{\"robots\":[").append(closest.robotA()).append(',').append(closest.robotB())
                    .append("],\"gapMm\":").append(number(closest.gapMm())).append(",\"t\":")
                    .append(number(closest.tS())).append('}');
        }
        text.append(",\"overlaps\":[");
        List<GapReport.Overlap> overlaps = gaps.overlaps();
        for (int i = 0; i < overlaps.size(); i++) {
            GapReport.Overlap o = overlaps.get(i);
            text.append(i == 0 ? "" : ",").append("{\"robots\":[").append(o.robotA()).append(',').append(o.robotB())
                    .append("],\"startS\":").append(number(o.startS())).append(",\"endS\":").append(number(o.endS()))
                    .append(",\"open\":").append(o.open()).append(",\"depthMm\":").append(number(o.depthMm()))
                    .append(",\"deepestS\":").append(number(o.deepestS())).append('}');
        }
        text.append("],\"maxOverlapMm\":").append(maxOverlapMm == null ? "null" : number(maxOverlapMm));
        out.println(text.append('}'));
    }

    /** A number as JSON writes it: no exponent, at most microsecond (or micrometre) digits. */
    private static String number(double value) {
        return new java.math.BigDecimal(value).setScale(6, java.math.RoundingMode.HALF_EVEN).stripTrailingZeros()
                .toPlainString();
    }

    private static String quote(String text) {
        StringBuilder quoted = new StringBuilder("\"");
        for (char c : text.toCharArray()) {
            if (c == '"' || c == '\\') {
                quoted.append('\\').append(c);
            } else if (c < 0x20) {
                quoted.append(String.format(Locale.ROOT, "\\u%04x", (int) c));
            } else {
                quoted.append(c);
            }
        }
        return quoted.append('"').toString();
    }
}
