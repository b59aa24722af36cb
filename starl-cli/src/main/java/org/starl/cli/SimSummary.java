package org.starl.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.PrintWriter;
import java.math.BigDecimal;
import java.math.RoundingMode;
import java.util.Locale;
import org.starl.sim.check.Violation;
import org.starl.sim.engine.ClosestRobots;
import org.starl.sim.engine.RobotSummary;
import org.starl.sim.engine.Simulation;
import org.starl.sim.text.Counted;

/**
 * What {@code starl sim} prints on stdout at the end of a run (docs/reference/cli.md): the run,
 * a row per robot, the radio, the closest robots, the trace's length and, with {@code --fail-on},
 * the verdict; as text, or with {@code --json} as one JSON object of the same facts.
 *
 * @param traceLines the lines of the trace written, or -1 if none was asked for
 * @param verdict    the verdict of {@code --fail-on}, or null without it or after Ctrl-C
 */
record SimSummary(String scenario, long seed, Simulation.Result result, double wallS, long traceLines,
                  FailOn.Verdict verdict) {
    private static final ObjectMapper JSON = new ObjectMapper();

    /** The summary as text. */
    void printText(PrintWriter out) {
        out.printf(Locale.ROOT, "%s: %.1f s of virtual time in %.1f s (%s real time), ended by %s%n", scenario,
                result.endS(), wallS, speedUp(), result.reason().traceName());
        out.printf(Locale.ROOT, "%5s  %-24s %6s %6s %6s %8s %10s%n", "robot", "platform", "calls", "done", "failed",
                "gave-up", "travelled");
        for (RobotSummary robot : result.robots()) {
            out.printf(Locale.ROOT, "%5d  %-24s %6d %6d %6d %8d %8.2f m%s%n", robot.id(), robot.platform(), robot.calls(),
                    robot.done(), robot.failed(), robot.gaveUp(), robot.travelledMm() / 1000,
                    robot.crashed() ? "  (crashed)" : robot.stopReason() != null ? "  (" + robot.stopReason() + ")" : "");
        }
        out.printf(Locale.ROOT, "radio: %,d sent, %,d delivered, %,d lost%n", result.messagesSent(),
                result.messagesDelivered(), result.messagesLost());
        ClosestRobots closest = result.closestRobots();
        if (closest != null) {
            out.printf(Locale.ROOT, "closest robots: %d and %d, %s at %.2f s%n", closest.robot(), closest.other(),
                    closest.gapMm() < 0 ? String.format(Locale.ROOT, "overlapping by %.1f mm", closest.overlapMm())
                            : String.format(Locale.ROOT, "%.1f mm apart", closest.gapMm()),
                    closest.atS());
        }
        if (traceLines >= 0) {
            out.println("trace: " + Counted.of(traceLines, "line"));
        }
        if (result.reason() == Simulation.EndReason.INTERRUPTED) {
            out.println("interrupted by Ctrl-C: the summary and the trace are complete up to "
                    + String.format(Locale.ROOT, "%.2f s", result.endS()));
        }
        if (verdict != null) {
            printVerdict(out);
        }
        out.flush();
    }

    private void printVerdict(PrintWriter out) {
        String failOn = String.join(",", verdict.failOn().stream().map(Enum::name).toList());
        if (verdict.failOn().contains(FailOn.errors)) {
            out.println("--fail-on errors: " + (verdict.stopped().isEmpty() ? "no program stopped on a run-time error"
                    : Counted.of(verdict.stopped().size(), "program") + " stopped on a run-time error: fail"));
        }
        if (verdict.violations() != null) {
            for (Violation violation : verdict.violations()) {
                out.println("  " + violation);
            }
            out.println("--fail-on violations: " + (verdict.violations().isEmpty() ? "D1, D2, F1, F2 and A1 hold"
                    : Counted.of(verdict.violations().size(), "violation") + " of D1-A1: fail"));
        }
        if (verdict.failed()) {
            out.println("sim: failed (--fail-on " + failOn + "), exit 1");
        }
    }

    /** The summary as one JSON object on one line. */
    void printJson(PrintWriter out) {
        ObjectNode json = JSON.createObjectNode();
        json.put("scenario", scenario);
        json.put("seed", seed);
        json.put("endS", round(result.endS()));
        json.put("wallS", round(wallS));
        json.put("reason", result.reason().traceName());
        ArrayNode robots = json.putArray("robots");
        for (RobotSummary robot : result.robots()) {
            ObjectNode row = robots.addObject();
            row.put("id", robot.id());
            row.put("platform", robot.platform());
            row.put("calls", robot.calls());
            row.put("done", robot.done());
            row.put("failed", robot.failed());
            row.put("gaveUp", robot.gaveUp());
            row.put("travelledMm", round(robot.travelledMm()));
            row.put("crashed", robot.crashed());
            row.put("stopReason", robot.stopReason());
        }
        ObjectNode radio = json.putObject("radio");
        radio.put("sent", result.messagesSent());
        radio.put("delivered", result.messagesDelivered());
        radio.put("lost", result.messagesLost());
        ClosestRobots closest = result.closestRobots();
        if (closest == null) {
            json.putNull("closestRobots");
        } else {
            ObjectNode pair = json.putObject("closestRobots");
            pair.putArray("robots").add(closest.robot()).add(closest.other());
            pair.put("gapMm", round(closest.gapMm()));
            pair.put("atS", round(closest.atS()));
        }
        if (traceLines >= 0) {
            json.put("traceLines", traceLines);
        } else {
            json.putNull("traceLines");
        }
        if (verdict == null) {
            json.putNull("failOn");
        } else {
            ObjectNode failOn = json.putObject("failOn");
            ArrayNode asked = failOn.putArray("asked");
            verdict.failOn().forEach(f -> asked.add(f.name()));
            ArrayNode stopped = failOn.putArray("stoppedRobots");
            verdict.stopped().forEach(robot -> stopped.add(robot.id()));
            if (verdict.violations() == null) {
                failOn.putNull("violations");
            } else {
                ArrayNode list = failOn.putArray("violations");
                for (Violation v : verdict.violations()) {
                    list.addObject().put("robot", v.robot()).put("property", v.property()).put("t", v.t())
                            .put("why", v.why());
                }
            }
            failOn.put("failed", verdict.failed());
        }
        out.println(json);
        out.flush();
    }

    private String speedUp() {
        return wallS <= 0 ? "-" : String.format(Locale.ROOT, "%.0fx", result.endS() / wallS);
    }

    /** At most micro-units (microseconds, micrometres): the precision of the trace. */
    private static BigDecimal round(double value) {
        BigDecimal rounded = new BigDecimal(value).setScale(6, RoundingMode.HALF_EVEN).stripTrailingZeros();
        // A negative scale would be written with an exponent (1E+3).
        return rounded.scale() < 0 ? rounded.setScale(0) : rounded;
    }
}
