package org.starl.sim.check;

import java.util.Locale;

/**
 * One robustness value of a trace ({@link Robustness}): negative exactly when what it measures
 * fails, its size how far the trace is from the other side.
 *
 * @param name  {@code D1}, {@code D2}, {@code F1}, {@code F2}, {@code A1}, {@code unsafeClearance},
 *              {@code smallestGap}, {@code goalSlack} or {@code variable:NAME}
 * @param value the value; {@code +Infinity} when it is vacuous (nothing in the trace it could be measured on)
 * @param unit  {@code "mm"}, {@code "s"} or {@code ""}
 * @param robot the robot where the minimum was, -1 if none
 * @param tS    when the minimum was, s; NaN if nowhere
 * @param why   one sentence saying what the value was measured on
 */
public record RobustnessValue(String name, double value, String unit, int robot, double tS, String why) {

    /** True if the value is negative: the property fails. */
    public boolean fails() {
        return value < 0;
    }

    /** {@code D1 = 12.345 mm (robot 0 at 3.300 s): ...}; {@code +inf} for a vacuous value. */
    @Override
    public String toString() {
        String shown = Double.isInfinite(value) ? (value > 0 ? "+inf" : "-inf")
                : String.format(Locale.ROOT, "%.3f", value);
        String where = robot < 0 && Double.isNaN(tS) ? ""
                : robot < 0 ? String.format(Locale.ROOT, " (at %.3f s)", tS)
                : String.format(Locale.ROOT, " (robot %d at %.3f s)", robot, tS);
        return name + " = " + shown + (unit.isEmpty() ? "" : " " + unit) + where + ": " + why;
    }
}
