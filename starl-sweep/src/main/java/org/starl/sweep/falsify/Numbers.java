package org.starl.sweep.falsify;

import java.math.BigDecimal;

/** How the falsifier writes numbers: the same on every machine, whatever its locale. */
final class Numbers {
    private Numbers() {
    }

    /**
     * A double in the fewest digits that give it back, never with an exponent: {@code 0.1},
     * {@code 2500.0}; {@code inf} and {@code -inf} for the infinities, "" for NaN.
     */
    static String plain(double value) {
        if (Double.isNaN(value)) {
            return "";
        }
        if (Double.isInfinite(value)) {
            return value > 0 ? "inf" : "-inf";
        }
        String shortest = Double.toString(value);
        if (shortest.indexOf('E') < 0) {
            return shortest;
        }
        return BigDecimal.valueOf(value).stripTrailingZeros().toPlainString();
    }
}
