package org.starl.sweep.report;

import java.math.BigDecimal;
import java.util.Locale;

/** How the report and the query write numbers: the same on every machine, whatever its locale. */
final class Numbers {
    /** What stands for a statistic of no runs. */
    static final String NONE = "n/a";

    private Numbers() {
    }

    /** A rate or an end of its interval: four decimals. */
    static String fraction(double value) {
        return Double.isNaN(value) ? NONE : String.format(Locale.ROOT, "%.4f", value);
    }

    /** A time, s: two decimals. */
    static String seconds(double value) {
        return Double.isNaN(value) ? NONE : String.format(Locale.ROOT, "%.2f", value);
    }

    /** A rate's interval: {@code [0.3968, 0.8922]}. */
    static String interval(GoalRate goal) {
        return goal.runs() == 0 ? NONE : "[" + fraction(goal.lower()) + ", " + fraction(goal.upper()) + "]";
    }

    /**
     * A double as it was written, in the fewest digits that give it back: {@code 0.1},
     * {@code 2.0}, {@code 0.00001} (never an exponent).
     */
    static String plain(double value) {
        String shortest = Double.toString(value);
        if (shortest.indexOf('E') < 0) {
            return shortest;
        }
        return BigDecimal.valueOf(value).stripTrailingZeros().toPlainString();
    }

    /** A parameter's value: a number {@link #plain}, a text as it is, no value as {@code null}. */
    static String value(Object value) {
        if (value instanceof Double number) {
            return plain(number);
        }
        return String.valueOf(value);
    }
}
