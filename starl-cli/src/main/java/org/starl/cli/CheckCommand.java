package org.starl.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;
import org.starl.sim.check.GapReport;
import org.starl.sim.check.RobotGaps;
import org.starl.sim.check.Robustness;
import org.starl.sim.check.RobustnessGoal;
import org.starl.sim.check.RobustnessReport;
import org.starl.sim.check.RobustnessValue;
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
 * came to each other: the smallest gap and the overlaps ({@link RobotGaps}); with
 * {@code --robustness}, the trace's robustness values ({@link Robustness}). Exit 0 if all holds,
 * 1 on a violation or (with {@code --max-overlap}) a deeper overlap, 64 on a bad option, 65 if
 * the trace cannot be read or (unless {@code --allow-incomplete}) has no end line, 66 if it does
 * not exist.
 */
@Command(name = "check", mixinStandardHelpOptions = true,
        description = {"Check D1, D2, F1, F2 and A1 on a trace, and how close the robots came.",
            "After the properties, the smallest gap between two robots and every overlap (from the recorded position "
                + "fixes, sensor noise included); with --robustness, how far the trace is from breaking each property "
                + "(negative: it fails)."},
        footerHeading = "%nExamples:%n",
        footer = {"  starl check out/tour.jsonl",
            "  starl check out/swap.jsonl --max-overlap 5 --json",
            "  starl check out/tour.jsonl --robustness --deadline 60 --want leg=4"},
        exitCodeListHeading = "%nExit codes:%n",
        exitCodeList = {"0:all holds",
            "1:a property is violated, or an overlap is deeper than --max-overlap",
            "64:a bad option (a --want naming a variable the trace does not record, too)",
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

    @Option(names = "--robustness",
            description = "after the report, the robustness values: for each property how far the trace is from "
                    + "breaking it, negative if it fails (docs/falsify.md)")
    private boolean robustness;

    @Option(names = "--deadline", paramLabel = "S",
            description = "with the robustness values (implies --robustness), goalSlack: S less the time every robot "
                    + "was done (negative if the run never stopped all done)")
    private Double deadlineS;

    @Option(names = "--want", paramLabel = "NAME=VALUE",
            description = "with the robustness values (implies --robustness; repeatable), variable:NAME: minus how far "
                    + "the worst robot's final value of the recorded variable NAME is from VALUE (a number; a boolean "
                    + "is 1 or 0)")
    private List<String> wanted = new ArrayList<>();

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
        RobustnessGoal goal = goal();
        if (goal == null) {
            return StarlCommand.EXIT_USAGE;
        }
        boolean measure = robustness || goal.deadlineS() != null || !goal.wantedVariables().isEmpty();
        Trace trace;
        try {
            Path file = MissingInputFile.check(traceFile);
            trace = goal.wantedVariables().isEmpty() ? Trace.read(file) : Trace.readWithVariables(file);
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
        RobustnessReport values = null;
        if (measure) {
            try {
                values = Robustness.measure(trace, gaps, goal, slackS);
            } catch (IllegalArgumentException e) {
                // What the goal asks that the trace cannot give: a variable it does not record or that is no number.
                spec.commandLine().getErr().println("starl check: --want: " + e.getMessage());
                return StarlCommand.EXIT_USAGE;
            }
        }
        if (json) {
            printJson(out, trace, violations, gaps, ok, values);
        } else {
            for (Violation violation : violations) {
                out.println(violation);
            }
            out.printf(Locale.ROOT, "%s: %s, %.1f s%s: %s%n", trace.scenario(), Counted.of(trace.robots().size(), "robot"),
                    trace.endS(), trace.completeness().complete() ? "" : " (incomplete)",
                    violations.isEmpty() ? "D1, D2, F1, F2 and A1 hold" : Counted.of(violations.size(), "violation"));
            printGaps(out, gaps, tooDeep);
            if (values != null) {
                printRobustness(out, values);
            }
        }
        out.flush();
        return ok ? 0 : 1;
    }

    /** The goal of --deadline and --want; null (with a message) if one is bad. */
    private RobustnessGoal goal() {
        PrintWriter err = spec.commandLine().getErr();
        if (deadlineS != null && !(deadlineS >= 0 && Double.isFinite(deadlineS))) {
            err.println("starl check: --deadline must be a number of seconds >= 0, not " + deadlineS);
            return null;
        }
        Map<String, Double> wantedVariables = new LinkedHashMap<>();
        for (String want : wanted) {
            int equals = want.indexOf('=');
            String name = equals < 0 ? "" : want.substring(0, equals).trim();
            Double value = equals < 0 ? null : parseNumber(want.substring(equals + 1).trim());
            if (name.isEmpty() || value == null) {
                err.println("starl check: --want " + want + ": must be NAME=VALUE, a recorded variable and a number, "
                        + "e.g. --want leg=4");
                return null;
            }
            if (wantedVariables.put(name, value) != null) {
                err.println("starl check: --want " + want + ": " + name + " is wanted twice");
                return null;
            }
        }
        return new RobustnessGoal(deadlineS, wantedVariables);
    }

    /** A finite number, a boolean as 1 or 0; null if {@code text} is neither. */
    private static Double parseNumber(String text) {
        if (text.equals("true") || text.equals("false")) {
            return text.equals("true") ? 1.0 : 0.0;
        }
        try {
            double value = Double.parseDouble(text);
            return Double.isFinite(value) && !text.endsWith("d") && !text.endsWith("D") && !text.endsWith("f")
                    && !text.endsWith("F") ? value : null;
        } catch (NumberFormatException e) {
            return null;
        }
    }

    private static void printRobustness(PrintWriter out, RobustnessReport report) {
        List<String[]> rows = new ArrayList<>();
        rows.add(new String[] {"name", "value", "unit", "where", "why"});
        for (RobustnessValue value : report.values()) {
            rows.add(new String[] {value.name(), shown(value.value()), value.unit(), where(value), value.why()});
        }
        int[] widths = new int[4];
        for (String[] row : rows) {
            for (int i = 0; i < widths.length; i++) {
                widths[i] = Math.max(widths[i], row[i].length());
            }
        }
        out.println("robustness (negative: the property fails; +inf: vacuous, nothing to measure it on):");
        for (String[] row : rows) {
            // Names and units to the left, values to the right, so that the decimal points line up.
            String line = String.format(Locale.ROOT, "  %-" + widths[0] + "s  %" + widths[1] + "s  %-" + widths[2]
                    + "s  %-" + widths[3] + "s  %s", row[0], row[1], row[2], row[3], row[4]);
            out.println(line.stripTrailing());
        }
    }

    /** A value with 3 decimals; {@code +inf} (or {@code -inf}) if it is not finite. */
    private static String shown(double value) {
        return Double.isInfinite(value) ? (value > 0 ? "+inf" : "-inf") : String.format(Locale.ROOT, "%.3f", value);
    }

    private static String where(RobustnessValue value) {
        if (Double.isNaN(value.tS())) {
            return value.robot() < 0 ? "-" : "robot " + value.robot();
        }
        String at = String.format(Locale.ROOT, "%.3f s", value.tS());
        return value.robot() < 0 ? at : "robot " + value.robot() + ", " + at;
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

    private void printJson(PrintWriter out, Trace trace, List<Violation> violations, GapReport gaps, boolean ok,
                           RobustnessReport values) {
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
        if (values != null) {
            text.append(",\"robustness\":[");
            for (int i = 0; i < values.values().size(); i++) {
                RobustnessValue v = values.values().get(i);
                text.append(i == 0 ? "" : ",").append("{\"name\":").append(quote(v.name())).append(",\"value\":")
                        .append(value(v.value())).append(",\"unit\":").append(quote(v.unit())).append(",\"robot\":")
                        .append(v.robot() < 0 ? "null" : Integer.toString(v.robot())).append(",\"t\":")
                        .append(Double.isNaN(v.tS()) ? "null" : number(v.tS())).append(",\"why\":")
                        .append(quote(v.why())).append('}');
            }
            text.append(']');
        }
        out.println(text.append('}'));
    }

    /**
     * A robustness value in JSON: {@code "+inf"} or {@code "-inf"} if not finite; a value so near 0
     * that six decimals would show 0 keeps its sign in full ({@code -4.9E-324}: D2 just failing).
     */
    private static String value(double value) {
        if (Double.isInfinite(value)) {
            return value > 0 ? "\"+inf\"" : "\"-inf\"";
        }
        String shown = number(value);
        return shown.equals("0") && value != 0 ? Double.toString(value) : shown;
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
