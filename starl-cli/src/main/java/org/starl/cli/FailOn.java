package org.starl.cli;

import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import org.starl.sim.check.Violation;
import org.starl.sim.engine.RobotSummary;
import org.starl.sim.engine.Simulation;

/**
 * What {@code starl sim --fail-on} makes fail the command (exit 1), for CI: a program that stopped
 * on a run-time error, a D1–A1 violation the checker finds on the run's own trace.
 */
enum FailOn {
    /** A program of any robot stopped on a run-time error. */
    errors,
    /** The checker finds a violation of D1, D2, F1, F2 or A1 in the run's trace. */
    violations;

    /**
     * What the run did that {@code failOn} names.
     *
     * @param stopped    the robots whose program stopped on a run-time error (if {@code errors} is asked)
     * @param violations the violations found (if {@code violations} is asked), else null: not checked
     */
    record Verdict(Set<FailOn> failOn, List<RobotSummary> stopped, List<Violation> violations) {
        /** True if something {@code failOn} names happened. */
        boolean failed() {
            return !stopped.isEmpty() || (violations != null && !violations.isEmpty());
        }

        /** The verdict on {@code result} and, if asked, the checker's {@code violations}. */
        static Verdict of(Set<FailOn> failOn, Simulation.Result result, List<Violation> violations) {
            List<RobotSummary> stopped = new ArrayList<>();
            if (failOn.contains(errors)) {
                for (RobotSummary robot : result.robots()) {
                    if (robot.stopReason() != null) {
                        stopped.add(robot);
                    }
                }
            }
            return new Verdict(failOn, stopped, failOn.contains(FailOn.violations) ? violations : null);
        }
    }
}
