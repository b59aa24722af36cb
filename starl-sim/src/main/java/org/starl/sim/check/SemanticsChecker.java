package org.starl.sim.check;

import java.util.ArrayList;
import java.util.List;
import java.util.function.Consumer;
import java.util.function.Predicate;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;

/**
 * Checks D1, D2, F1, F2 and A1 (SEMANTICS §2) on a trace, each robot with its own q_d, d_t
 * and workspace dimension from the header.
 *
 * <p>Between two calls, {@code currentPos} and the flags are piecewise constant: each holds
 * from its event until the next. A segment runs from a call to the next call (or the end of
 * the trace). Positions in a trace are rounded to 0.001 mm, so reach and crossed are judged
 * generously ({@code q_d + 0.001 mm}) where the property needs them to have happened (D1, F1)
 * and strictly ({@code q_d - 0.001 mm}) where it needs them to have persisted (D2, F2).
 *
 * <p>D2 and F2 promise the flag only "eventually": they are judged where the spell of reach
 * (or crossed) reached {@code d_t} at least {@code slackS} before the segment ends, so that a
 * trace cut short right after a spell is not blamed for a flag the controller had no time to
 * set.
 *
 * <p>{@link Robustness} measures by how much each property holds or fails, on the same segments
 * ({@link #forEachSegment}) with the same comparisons.
 */
public final class SemanticsChecker {
    /** The slack used unless another is given: 0.5 s, several control periods of any platform. */
    public static final double DEFAULT_SLACK_S = 0.5;
    /** The rounding of positions in a trace: reach and crossed are judged this much generously or strictly. */
    static final double ROUNDING_MM = 0.001;

    private final double slackS;

    /** A checker with {@link #DEFAULT_SLACK_S}. */
    public SemanticsChecker() {
        this(DEFAULT_SLACK_S);
    }

    /** A checker that judges D2 and F2 only where {@code slackS} remains after the spell. */
    public SemanticsChecker(double slackS) {
        if (!(slackS >= 0)) {
            throw new IllegalArgumentException("slack must not be negative");
        }
        this.slackS = slackS;
    }

    /** Every violation in the trace, robot by robot, in time order. */
    public List<Violation> check(Trace trace) {
        List<Violation> violations = new ArrayList<>();
        for (Trace.RobotTrace robot : trace.robots()) {
            checkRobot(robot, trace.endS(), violations);
        }
        return violations;
    }

    /** The state between two events. */
    record State(double t, ItemPosition position, boolean active, boolean done, boolean failed) {
    }

    /**
     * One {@code doReachAvoid} segment of a robot: its call, the states from the call on (the
     * first is the state at the call, with the flags from before it) and when it ends (the next
     * call, the program's stop, or the end of the trace).
     */
    record Segment(Trace.RobotTrace robot, Trace.Call call, List<State> states, double endS) {
    }

    private void checkRobot(Trace.RobotTrace robot, double endS, List<Violation> violations) {
        forEachSegment(robot, endS, segment -> checkSegment(robot, segment.call(), segment.states(), segment.endS(),
                violations));
    }

    /** Tells {@code visitor} each segment of {@code robot}, in time order; {@code endS} is the trace's end. */
    static void forEachSegment(Trace.RobotTrace robot, double endS, Consumer<Segment> visitor) {
        List<Trace.Event> events = robot.events();
        ItemPosition position = null;
        boolean active = false;
        boolean done = false;
        boolean failed = false;
        Trace.Call call = null;
        List<State> segment = new ArrayList<>();
        for (Trace.Event event : events) {
            if (event instanceof Trace.Call next) {
                if (call != null) {
                    visitor.accept(new Segment(robot, call, segment, next.t()));
                }
                call = next;
                segment = new ArrayList<>();
                segment.add(new State(next.t(), position, active, done, failed));
                continue;
            }
            if (event instanceof Trace.Stopped stopped) {
                // The controller halted with the program: what happens after is no call's to judge.
                if (call != null) {
                    visitor.accept(new Segment(robot, call, segment, stopped.t()));
                }
                return;
            }
            if (event instanceof Trace.Position p) {
                position = p.position();
            } else if (event instanceof Trace.Flags f) {
                active = f.active();
                done = f.done();
                failed = f.failed();
            }
            if (call != null) {
                segment.add(new State(event.t(), position, active, done, failed));
            }
        }
        if (call != null) {
            visitor.accept(new Segment(robot, call, segment, endS));
        }
    }

    private void checkSegment(Trace.RobotTrace robot, Trace.Call call, List<State> states, double endS,
                              List<Violation> violations) {
        double qd = robot.qdMm();
        Predicate<State> reachLoose = s -> distance(robot, s.position(), call.target()) <= qd + ROUNDING_MM;
        Predicate<State> crossedLoose = s -> distanceToUnsafe(robot, s.position(), call.unsafe()) <= qd + ROUNDING_MM;
        Predicate<State> reachStrict = s -> distance(robot, s.position(), call.target()) <= qd - ROUNDING_MM;
        Predicate<State> crossedStrict = s -> distanceToUnsafe(robot, s.position(), call.unsafe()) <= qd - ROUNDING_MM;

        boolean reachSeen = false;
        boolean crossedSeen = false;
        boolean doneSeen = false;
        boolean failedSeen = false;
        boolean reportedD1 = false;
        boolean reportedF1 = false;
        boolean reportedA1 = false;
        // The state at the call itself is the flags the call left: the call resets them.
        for (int i = 0; i < states.size(); i++) {
            State s = states.get(i);
            boolean atCall = i == 0;
            reachSeen |= reachLoose.test(s);
            crossedSeen |= crossedLoose.test(s);
            if (atCall) {
                continue;
            }
            if (s.done() && !reachSeen && !reportedD1) {
                violations.add(new Violation(robot.id(), "D1", s.t(), "done was set but the robot was never within q_d ("
                        + qd + " mm) of the target " + call.target().format(0) + " since the call at " + call.t() + " s"));
                reportedD1 = true;
            }
            if (s.failed() && !crossedSeen && !reportedF1) {
                violations.add(new Violation(robot.id(), "F1", s.t(), "failed was set but the robot was never within q_d ("
                        + qd + " mm) of the unsafe set since the call at " + call.t() + " s"));
                reportedF1 = true;
            }
            if (s.active() && (s.done() || s.failed() || doneSeen || failedSeen) && !reportedA1) {
                violations.add(new Violation(robot.id(), "A1", s.t(), "active is set after done or failed held since the "
                        + "call at " + call.t() + " s"));
                reportedA1 = true;
            }
            doneSeen |= s.done();
            failedSeen |= s.failed();
        }
        State last = states.get(states.size() - 1);
        double spell = persistedUntil(states, reachStrict, robot.dtS(), endS);
        if (spell >= 0 && spell + slackS <= endS && !last.done()) {
            violations.add(new Violation(robot.id(), "D2", spell, "the robot stayed within q_d of the target for d_t ("
                    + robot.dtS() + " s) by " + spell + " s, but done is not set at the end of the segment (" + endS
                    + " s)"));
        }
        double crossedSpell = persistedUntil(states, crossedStrict, robot.dtS(), endS);
        if (crossedSpell >= 0 && crossedSpell + slackS <= endS && !last.failed()) {
            violations.add(new Violation(robot.id(), "F2", crossedSpell, "the robot stayed within q_d of the unsafe set "
                    + "for d_t (" + robot.dtS() + " s) by " + crossedSpell + " s, but failed is not set at the end of the "
                    + "segment (" + endS + " s)"));
        }
        if (last.done() && doneClearedAfterSet(states)) {
            violations.add(new Violation(robot.id(), "D2", last.t(), "done was cleared without a new call"));
        }
    }

    /**
     * The first time by which {@code holds} has held continuously for {@code dtS}, or -1.
     * The segment's end counts as the end of the last spell.
     */
    private static double persistedUntil(List<State> states, Predicate<State> holds, double dtS, double endS) {
        double since = -1;
        for (int i = 1; i < states.size(); i++) {
            State s = states.get(i);
            if (holds.test(s)) {
                if (since < 0) {
                    since = s.t();
                }
            } else if (since >= 0) {
                if (s.t() - since >= dtS) {
                    return since + dtS;
                }
                since = -1;
            }
        }
        return since >= 0 && endS - since >= dtS ? since + dtS : -1;
    }

    private static boolean doneClearedAfterSet(List<State> states) {
        boolean set = false;
        for (int i = 1; i < states.size(); i++) {
            if (states.get(i).done()) {
                set = true;
            } else if (set) {
                return true;
            }
        }
        return false;
    }

    /** The distance from {@code p} to {@code target} as the checker measures it: in the plane for a 2-D robot. */
    static double distance(Trace.RobotTrace robot, ItemPosition p, ItemPosition target) {
        if (p == null) {
            return Double.POSITIVE_INFINITY;
        }
        return robot.dims() == 2 ? p.planarDistance(target) : p.distance(target);
    }

    /** The distance from {@code p} to {@code unsafe}; infinite for the empty set or no position yet. */
    static double distanceToUnsafe(Trace.RobotTrace robot, ItemPosition p, Obstacles unsafe) {
        if (p == null || unsafe.isEmpty()) {
            return Double.POSITIVE_INFINITY;
        }
        return unsafe.distanceMm(p, robot.dims());
    }
}
