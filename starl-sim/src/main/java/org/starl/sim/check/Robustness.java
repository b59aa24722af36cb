package org.starl.sim.check;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeSet;
import org.starl.sim.trace.TraceFormatException;

/**
 * The robustness values of a trace: for each property a number that is negative exactly when the
 * property fails and whose size says by how much it holds or fails, so that a search over scenario
 * parameters (a falsifier) can descend on it. Each is the minimum over robots and over their
 * {@code doReachAvoid} segments (as {@link SemanticsChecker} cuts them); {@code +Infinity} where
 * the property is vacuous (D1 when no robot ever set {@code done}).
 *
 * <ul>
 *   <li>{@code D1} (mm), per segment in which {@code done} was set: {@code (q_d + 0.001)} less the
 *       smallest distance to the target from the call to the moment {@code done} was first set,
 *       measured as the checker measures it. Negative exactly when the checker reports D1; 0 holds.
 *   <li>{@code F1} (mm): the same with {@code failed} and the distance to the call's unsafe set.
 *   <li>{@code D2} (s), per segment: if {@code done} is not set at the segment's end, the least over
 *       the spells within {@code q_d - 0.001} of the target of
 *       {@code max(d_t - spell length, spell start + d_t + slack - segment end)}: how much the spell
 *       fell short of {@code d_t}, or how late it reached {@code d_t} to be judged. If {@code done}
 *       is set at the end, {@code +Infinity}, unless {@code done} was cleared after being set without
 *       a new call: then minus how long it stayed cleared (at least 0.001 s). The checker counts a
 *       spell of exactly {@code d_t} completed exactly {@code slack} before the end as a violation,
 *       so a margin of exactly 0 is reported as {@code -Double.MIN_VALUE}: D2 is negative exactly
 *       when the checker reports D2, and never 0.
 *   <li>{@code F2} (s): the same with {@code failed} and the unsafe set (the checker has no
 *       "cleared" rule for {@code failed}).
 *   <li>{@code A1} (no unit): +1 if A1 holds, -1 if the checker reports it; A1 is about the flags
 *       alone, so it has no margin. {@code +Infinity} for a trace without calls.
 *   <li>{@code unsafeClearance} (mm): the least, over robots and the states of their segments, of the
 *       distance to the segment's unsafe set less {@code q_d}. Negative when a robot came closer than
 *       {@code q_d} to the unsafe set; 0 is exactly {@code q_d}. {@code +Infinity} when no call had an
 *       unsafe set.
 *   <li>{@code unsafeDwell} (s): the least, over robots and segments with an unsafe set, of
 *       {@code d_t} less the longest spell the robot stayed within {@code q_d - 0.001} of the unsafe
 *       set (the spells F2 judges). Negative when a robot stayed there longer than {@code d_t}: what
 *       obliges a controller to set {@code failed} (F2), so a correct controller has failed the
 *       call; 0 is a spell of exactly {@code d_t}. A segment that never came so close counts
 *       {@code d_t} plus {@value #DWELL_SLOPE_S_PER_MM} s for each millimetre of its closest approach
 *       beyond {@code q_d - 0.001}: a slope for a search to descend from far away, which keeps the
 *       value positive there. {@code +Infinity} when no call had an unsafe set.
 *   <li>{@code smallestGap} (mm): the smallest gap between two robots' bodies ({@link GapReport});
 *       negative is an overlap, 0 touching. {@code +Infinity} with fewer than two robots.
 *   <li>{@code goalSlack} (s), with a deadline: the deadline less the time the run stopped because
 *       every robot was done (the end line's reason {@code allDone}; the end line's time). A run that
 *       stopped otherwise (its time limit, interrupted, or a trace without its end line) has
 *       {@code min(deadline - end, -0.001)}: always negative. 0 (done exactly at the deadline) holds.
 *   <li>{@code variable:NAME} (no unit), per wanted variable: {@code -|final value - wanted|} for the
 *       robot farthest from it, among the robots whose trace records the variable (a boolean counts
 *       as 1 or 0). It is never positive: 0 means every robot ends with the wanted value, and counts
 *       as holding.
 * </ul>
 *
 * <p>The rule for every value is the same: {@code value < 0} fails, {@code value >= 0} holds.
 */
public final class Robustness {
    /** Names of the values measured for every goal, in order. */
    private static final List<String> SEMANTIC_NAMES = List.of("D1", "D2", "F1", "F2", "A1", "unsafeClearance",
            "unsafeDwell", "smallestGap");
    /** What a millimetre of clearance beyond {@code q_d} adds to {@code unsafeDwell}, s: one millisecond. */
    static final double DWELL_SLOPE_S_PER_MM = 0.001;
    /** How negative a run that never stopped all done is at least, s: its goal slack must be negative. */
    static final double NOT_DONE_S = 0.001;
    /** How long a cleared {@code done} counts at least, s: a clearing is a D2 violation, so D2 must be negative. */
    static final double CLEARED_S = 0.001;

    private Robustness() {
    }

    /**
     * Measures every value of the trace {@code traceFile}, reading it once; {@code slackS} as the
     * checker's ({@link SemanticsChecker#DEFAULT_SLACK_S} by default).
     *
     * @throws IllegalArgumentException if a wanted variable is not recorded in the trace or is not a
     *                                  number (the message names it and what the trace records), or
     *                                  {@code slackS} is negative
     */
    public static RobustnessReport measure(Path traceFile, RobustnessGoal goal, double slackS)
            throws TraceFormatException {
        Trace trace = goal.wantedVariables().isEmpty() ? Trace.read(traceFile) : Trace.readWithVariables(traceFile);
        return measure(trace, goal, slackS);
    }

    /**
     * Measures every value of {@code trace}; its variables must have been read
     * ({@link Trace#readWithVariables}) if the goal wants any.
     */
    public static RobustnessReport measure(Trace trace, RobustnessGoal goal, double slackS) {
        return measure(trace, RobotGaps.measure(trace), goal, slackS);
    }

    /** Measures every value of {@code trace}, with its gaps measured already ({@code starl check} has them). */
    public static RobustnessReport measure(Trace trace, GapReport gaps, RobustnessGoal goal, double slackS) {
        if (!(slackS >= 0)) {
            throw new IllegalArgumentException("slack must not be negative");
        }
        // The variables first: a goal naming a variable the trace lacks is refused before any work.
        List<RobustnessValue> variables = new ArrayList<>();
        for (Map.Entry<String, Double> wanted : goal.wantedVariables().entrySet()) {
            variables.add(variable(trace, wanted.getKey(), wanted.getValue()));
        }
        Semantics semantics = new Semantics(slackS);
        for (Trace.RobotTrace robot : trace.robots()) {
            SemanticsChecker.forEachSegment(robot, trace.endS(), semantics::segment);
        }
        List<RobustnessValue> values = new ArrayList<>(semantics.values());
        values.add(smallestGap(gaps));
        if (goal.deadlineS() != null) {
            values.add(goalSlack(trace, goal.deadlineS()));
        }
        values.addAll(variables);
        return new RobustnessReport(values);
    }

    /**
     * The names {@link #measure} gives for {@code goal}, in order: D1, D2, F1, F2, A1,
     * unsafeClearance, unsafeDwell, smallestGap, then goalSlack if the goal has a deadline, then
     * {@code variable:NAME} for each wanted variable.
     */
    public static List<String> names(RobustnessGoal goal) {
        List<String> names = new ArrayList<>(SEMANTIC_NAMES);
        if (goal.deadlineS() != null) {
            names.add("goalSlack");
        }
        for (String variable : goal.wantedVariables().keySet()) {
            names.add("variable:" + variable);
        }
        return List.copyOf(names);
    }

    /** The least value offered so far, where it was and why; the first of equal values is kept. */
    private static final class Least {
        private final String name;
        private final String unit;
        private final String vacuous;
        private double value = Double.POSITIVE_INFINITY;
        private int robot = -1;
        private double tS = Double.NaN;
        private String why;

        Least(String name, String unit, String vacuous) {
            this.name = name;
            this.unit = unit;
            this.vacuous = vacuous;
        }

        /** True if {@code candidate} is the new least: the caller then says why. */
        boolean lower(double candidate, int candidateRobot, double candidateS) {
            if (!(candidate < value)) {
                return false;
            }
            value = candidate;
            robot = candidateRobot;
            tS = candidateS;
            return true;
        }

        RobustnessValue result() {
            return why == null ? new RobustnessValue(name, value, unit, -1, Double.NaN, vacuous)
                    : new RobustnessValue(name, value, unit, robot, tS, why);
        }
    }

    /** D1 to A1 and the unsafe clearance, segment by segment. */
    private static final class Semantics {
        private final double slackS;
        private final Least d1 = new Least("D1", "mm", "vacuous: no robot set done");
        private final Least d2 = new Least("D2", "s", "vacuous: no robot stayed within q_d of its target with done "
                + "unset at the end of the segment, nor cleared done");
        private final Least f1 = new Least("F1", "mm", "vacuous: no robot set failed");
        private final Least f2 = new Least("F2", "s", "vacuous: no robot stayed within q_d of its unsafe set with "
                + "failed unset at the end of the segment");
        private final Least a1 = new Least("A1", "", "vacuous: no robot made a doReachAvoid call");
        private final Least clearance = new Least("unsafeClearance", "mm", "vacuous: no call had an unsafe set");
        private final Least dwell = new Least("unsafeDwell", "s", "vacuous: no call had an unsafe set");

        Semantics(double slackS) {
            this.slackS = slackS;
        }

        List<RobustnessValue> values() {
            return List.of(d1.result(), d2.result(), f1.result(), f2.result(), a1.result(), clearance.result(),
                    dwell.result());
        }

        void segment(SemanticsChecker.Segment segment) {
            reached(segment, d1, true);
            reached(segment, f1, false);
            persisted(segment, d2, true);
            persisted(segment, f2, false);
            active(segment);
            clearance(segment);
            dwell(segment);
        }

        private static double distance(SemanticsChecker.Segment segment, SemanticsChecker.State state, boolean target) {
            return target ? SemanticsChecker.distance(segment.robot(), state.position(), segment.call().target())
                    : SemanticsChecker.distanceToUnsafe(segment.robot(), state.position(), segment.call().unsafe());
        }

        private static boolean flag(SemanticsChecker.State state, boolean done) {
            return done ? state.done() : state.failed();
        }

        /** D1 ({@code target}) or F1: the margin of the closest approach before the flag was first set. */
        private static void reached(SemanticsChecker.Segment segment, Least least, boolean target) {
            List<SemanticsChecker.State> states = segment.states();
            double closestMm = Double.POSITIVE_INFINITY;
            for (int i = 0; i < states.size(); i++) {
                SemanticsChecker.State state = states.get(i);
                closestMm = Math.min(closestMm, distance(segment, state, target));
                // The state at the call carries the flags from before it: the checker skips them too.
                if (i == 0 || !flag(state, target)) {
                    continue;
                }
                Trace.RobotTrace robot = segment.robot();
                double looseMm = robot.qdMm() + SemanticsChecker.ROUNDING_MM;
                if (least.lower(looseMm - closestMm, robot.id(), state.t())) {
                    least.why = String.format(Locale.ROOT, "robot %d set %s at %.3f s; since the call at %.3f s it "
                            + "came within %.3f mm of the %s (q_d + 0.001 = %.3f mm)", robot.id(),
                            target ? "done" : "failed", state.t(), segment.call().t(), closestMm,
                            target ? "target" : "unsafe set", looseMm);
                }
                return;
            }
        }

        /** D2 ({@code target}) or F2. */
        private void persisted(SemanticsChecker.Segment segment, Least least, boolean target) {
            List<SemanticsChecker.State> states = segment.states();
            SemanticsChecker.State last = states.get(states.size() - 1);
            Trace.RobotTrace robot = segment.robot();
            if (flag(last, target)) {
                if (target) {
                    cleared(segment, least);
                }
                return;
            }
            double strictMm = robot.qdMm() - SemanticsChecker.ROUNDING_MM;
            double dtS = robot.dtS();
            double endS = segment.endS();
            // The spells exactly as SemanticsChecker's persistedUntil finds them, with its own sums.
            double since = -1;
            for (int i = 1; i <= states.size(); i++) {
                boolean holds = i < states.size() && distance(segment, states.get(i), target) <= strictMm;
                if (holds) {
                    if (since < 0) {
                        since = states.get(i).t();
                    }
                    continue;
                }
                if (since < 0) {
                    continue;
                }
                double untilS = i < states.size() ? states.get(i).t() : endS;
                double lengthS = untilS - since;
                double reachedS = since + dtS;
                double margin = Math.max(dtS - lengthS, reachedS + slackS - endS);
                // The checker's comparisons are >= and <=: a margin of exactly 0 is a violation.
                if (least.lower(margin == 0 ? -Double.MIN_VALUE : margin, robot.id(), reachedS)) {
                    least.why = String.format(Locale.ROOT, "robot %d stayed within q_d - 0.001 mm of the %s from "
                            + "%.3f s for %.3f s (d_t %s s, slack %s s, the segment ends at %.3f s), and %s is not "
                            + "set at the end of the segment", robot.id(), target ? "target" : "unsafe set", since,
                            lengthS, dtS, slackS, endS, target ? "done" : "failed");
                }
                since = -1;
            }
        }

        /** D2's other half: done set, cleared without a new call, and set again by the end. */
        private static void cleared(SemanticsChecker.Segment segment, Least least) {
            List<SemanticsChecker.State> states = segment.states();
            boolean set = false;
            for (int i = 1; i < states.size(); i++) {
                if (states.get(i).done()) {
                    set = true;
                } else if (set) {
                    double clearedAtS = states.get(i).t();
                    double setAgainS = clearedAtS;
                    for (int j = i + 1; j < states.size(); j++) {
                        if (states.get(j).done()) {
                            setAgainS = states.get(j).t();
                            break;
                        }
                    }
                    int robot = segment.robot().id();
                    if (least.lower(-Math.max(setAgainS - clearedAtS, CLEARED_S), robot, clearedAtS)) {
                        least.why = String.format(Locale.ROOT, "robot %d cleared done at %.3f s without a new call, "
                                + "for %.3f s", robot, clearedAtS, setAgainS - clearedAtS);
                    }
                    return;
                }
            }
        }

        private void active(SemanticsChecker.Segment segment) {
            List<SemanticsChecker.State> states = segment.states();
            int robot = segment.robot().id();
            boolean doneSeen = false;
            boolean failedSeen = false;
            for (int i = 1; i < states.size(); i++) {
                SemanticsChecker.State s = states.get(i);
                if (s.active() && (s.done() || s.failed() || doneSeen || failedSeen)) {
                    if (a1.lower(-1, robot, s.t())) {
                        a1.why = String.format(Locale.ROOT, "robot %d has active set at %.3f s after done or failed "
                                + "held since the call at %.3f s", robot, s.t(), segment.call().t());
                    }
                    return;
                }
                doneSeen |= s.done();
                failedSeen |= s.failed();
            }
            // A1 holding has no margin and no place: +1, robot -1, no time.
            if (a1.lower(1, -1, Double.NaN)) {
                a1.why = "active was never set together with or after done or failed since a call";
            }
        }

        private void clearance(SemanticsChecker.Segment segment) {
            if (segment.call().unsafe().isEmpty()) {
                return;
            }
            Trace.RobotTrace robot = segment.robot();
            for (SemanticsChecker.State state : segment.states()) {
                double clearanceMm = distance(segment, state, false) - robot.qdMm();
                if (clearance.lower(clearanceMm, robot.id(), state.t())) {
                    clearance.why = String.format(Locale.ROOT, "robot %d was %.3f mm from the unsafe set of its call "
                            + "at %.3f s (q_d %s mm)", robot.id(), clearanceMm + robot.qdMm(), segment.call().t(),
                            robot.qdMm());
                }
            }
        }

        /** The longest spell within {@code q_d - 0.001} of the unsafe set, short of {@code d_t}. */
        private void dwell(SemanticsChecker.Segment segment) {
            if (segment.call().unsafe().isEmpty()) {
                return;
            }
            Trace.RobotTrace robot = segment.robot();
            double strictMm = robot.qdMm() - SemanticsChecker.ROUNDING_MM;
            List<SemanticsChecker.State> states = segment.states();
            double longestS = 0;
            double longestFromS = Double.NaN;
            double closestMm = Double.POSITIVE_INFINITY;
            double since = -1;
            for (int i = 1; i <= states.size(); i++) {
                // Past the last state comes the segment's end, which closes a spell still going.
                boolean holds = false;
                if (i < states.size()) {
                    double distanceMm = distance(segment, states.get(i), false);
                    closestMm = Math.min(closestMm, distanceMm);
                    holds = distanceMm <= strictMm;
                }
                if (holds && since < 0) {
                    since = states.get(i).t();
                } else if (!holds && since >= 0) {
                    double lengthS = (i < states.size() ? states.get(i).t() : segment.endS()) - since;
                    if (lengthS > longestS) {
                        longestS = lengthS;
                        longestFromS = since;
                    }
                    since = -1;
                }
            }
            boolean never = Double.isNaN(longestFromS);
            // Never within the band: d_t and a slope towards it, so that far and near differ.
            double value = never ? robot.dtS() + DWELL_SLOPE_S_PER_MM * Math.max(0, closestMm - strictMm)
                    : robot.dtS() - longestS;
            if (dwell.lower(value, robot.id(), never ? segment.call().t() : longestFromS)) {
                dwell.why = never
                        ? String.format(Locale.ROOT, "robot %d never came within q_d - 0.001 mm of the unsafe set of "
                                + "its call at %.3f s: %.3f mm from it at the closest (d_t %s s, and 1 ms per mm "
                                + "beyond q_d)", robot.id(), segment.call().t(), closestMm, robot.dtS())
                        : String.format(Locale.ROOT, "robot %d stayed within q_d - 0.001 mm of the unsafe set of its "
                                + "call at %.3f s for %.3f s from %.3f s (d_t %s s)", robot.id(), segment.call().t(),
                                longestS, longestFromS, robot.dtS());
            }
        }
    }

    private static RobustnessValue smallestGap(GapReport gaps) {
        GapReport.Closest closest = gaps.closest();
        if (closest == null) {
            return new RobustnessValue("smallestGap", Double.POSITIVE_INFINITY, "mm", -1, Double.NaN,
                    "vacuous: fewer than two robots have positions");
        }
        return new RobustnessValue("smallestGap", closest.gapMm(), "mm", closest.robotA(), closest.tS(),
                closest.gapMm() < 0
                        ? String.format(Locale.ROOT, "the bodies of robots %d and %d overlapped by %.3f mm at %.3f s",
                                closest.robotA(), closest.robotB(), -closest.gapMm(), closest.tS())
                        : String.format(Locale.ROOT, "robots %d and %d came within %.3f mm of each other's bodies at "
                                + "%.3f s", closest.robotA(), closest.robotB(), closest.gapMm(), closest.tS()));
    }

    private static RobustnessValue goalSlack(Trace trace, double deadlineS) {
        double endS = trace.endS();
        if (trace.endReason().equals("allDone")) {
            return new RobustnessValue("goalSlack", deadlineS - endS, "s", -1, endS, String.format(Locale.ROOT,
                    "every robot was done at %.3f s, deadline %s s", endS, deadlineS));
        }
        String how = trace.endReason().isEmpty() ? "the trace has no end line"
                : "the run ended by '" + trace.endReason() + "'";
        return new RobustnessValue("goalSlack", Math.min(deadlineS - endS, -NOT_DONE_S), "s", -1, endS,
                String.format(Locale.ROOT, "the run never stopped all done: %s at %.3f s, deadline %s s", how, endS,
                        deadlineS));
    }

    private static RobustnessValue variable(Trace trace, String name, double wanted) {
        String label = "variable:" + name;
        RobustnessValue worst = null;
        for (Trace.RobotTrace robot : trace.robots()) {
            Trace.LastValue last = robot.variables().get(name);
            if (last == null) {
                continue;
            }
            if (Double.isNaN(last.number())) {
                throw new IllegalArgumentException("variable '" + name + "' of robot " + robot.id() + " ends as "
                        + last.json() + ", not a number: a wanted value is a number (a boolean counts as 1 or 0)");
            }
            // 0 - |d| rather than -|d|: a value met exactly is +0, not -0.
            double value = 0 - Math.abs(last.number() - wanted);
            if (worst == null || value < worst.value()) {
                worst = new RobustnessValue(label, value, "", robot.id(), last.t(), String.format(Locale.ROOT,
                        "robot %d ends with %s = %s (from %.3f s), wanted %s", robot.id(), name, last.json(), last.t(),
                        wanted));
            }
        }
        if (worst == null) {
            TreeSet<String> recorded = new TreeSet<>();
            for (Trace.RobotTrace robot : trace.robots()) {
                recorded.addAll(robot.variables().keySet());
            }
            throw new IllegalArgumentException("the trace records no variable '" + name + "': "
                    + (recorded.isEmpty() ? "it records none (a scenario's \"record\" or starl sim --record names "
                    + "the variables a trace records)" : "it records " + String.join(", ", recorded)));
        }
        return worst;
    }
}
