package org.starl.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.starl.sim.check.SemanticsChecker;
import org.starl.sim.check.Trace;
import org.starl.sim.check.TraceFormatException;
import org.starl.sim.check.TraceReader;
import org.starl.sim.check.Violation;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** {@code starl check TRACE.jsonl}: D1, D2, F1, F2 and A1 on a trace. */
@Command(name = "check", mixinStandardHelpOptions = true,
        description = "Check D1, D2, F1, F2 and A1 on a trace; exit 1 if any is violated.")
final class CheckCommand implements Callable<Integer> {

    @Parameters(paramLabel = "TRACE.jsonl", description = "a trace written by starl sim or starl run")
    private Path traceFile;

    @Option(names = "--json", description = "print the result as one JSON object")
    private boolean json;

    @Option(names = "--slack", paramLabel = "S", defaultValue = "0.5",
            description = "judge D2 and F2 only where S seconds remain after the dwell time (default: ${DEFAULT-VALUE})")
    private double slackS;

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() {
        PrintWriter out = spec.commandLine().getOut();
        if (!(slackS >= 0)) {
            spec.commandLine().getErr().println("starl check: --slack must not be negative");
            return StarlCommand.EXIT_USAGE;
        }
        Trace trace;
        try {
            trace = new TraceReader().read(traceFile);
        } catch (TraceFormatException e) {
            spec.commandLine().getErr().println(e.getMessage());
            return StarlCommand.EXIT_BAD_INPUT;
        }
        List<Violation> violations = new SemanticsChecker(slackS).check(trace);
        if (json) {
            printJson(out, trace, violations);
        } else {
            for (Violation violation : violations) {
                out.println(violation);
            }
            out.printf(Locale.ROOT, "%s: %d robots, %.1f s: %s%n", trace.scenario(), trace.robots().size(), trace.endS(),
                    violations.isEmpty() ? "D1, D2, F1, F2 and A1 hold" : violations.size() + " violation(s)");
        }
        out.flush();
        return violations.isEmpty() ? 0 : 1;
    }

    private static void printJson(PrintWriter out, Trace trace, List<Violation> violations) {
        StringBuilder text = new StringBuilder("{\"scenario\":").append(quote(trace.scenario()))
                .append(",\"robots\":").append(trace.robots().size())
                .append(",\"ok\":").append(violations.isEmpty()).append(",\"violations\":[");
        for (int i = 0; i < violations.size(); i++) {
            Violation v = violations.get(i);
            text.append(i == 0 ? "" : ",").append("{\"robot\":").append(v.robot()).append(",\"property\":")
                    .append(quote(v.property())).append(",\"t\":").append(v.t()).append(",\"why\":")
                    .append(quote(v.why())).append('}');
        }
        out.println(text.append("]}"));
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
