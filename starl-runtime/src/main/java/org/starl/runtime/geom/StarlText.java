package org.starl.runtime.geom;

import java.math.BigDecimal;
import java.math.MathContext;
import java.util.List;

/** How StarL turns values into text: string concatenation, {@code log}, traces. */
public final class StarlText {
    private static final double PLAIN_MIN = 1e-3;
    private static final double PLAIN_MAX = 1e15;

    private StarlText() {
    }

    /**
     * A Float as the shortest decimal that reads back as the same double, with at least one
     * digit after the point: {@code 16.0}, {@code 16.25}, {@code 0.1}. Magnitudes outside
     * [1e-3, 1e15) use scientific notation as Java writes it ({@code 1.0E20}).
     */
    public static String ofFloat(double value) {
        double magnitude = Math.abs(value);
        if (Double.isNaN(value) || Double.isInfinite(value)
                || (magnitude != 0 && (magnitude < PLAIN_MIN || magnitude >= PLAIN_MAX))) {
            return Double.toString(value);
        }
        if (value == Math.rint(value)) {
            return (long) value + ".0";
        }
        // JDK 17's Double.toString is not always the shortest form (fixed in JDK 19), so search.
        BigDecimal exact = new BigDecimal(value);
        for (int digits = 1; digits <= 17; digits++) {
            BigDecimal rounded = exact.round(new MathContext(digits));
            if (rounded.doubleValue() == value) {
                return rounded.stripTrailingZeros().toPlainString();
            }
        }
        return exact.toPlainString();
    }

    /** Any StarL value as text: Int as decimal, Float as {@link #ofFloat}, positions as {@code (x, y, z)}. */
    public static String of(Object value) {
        if (value instanceof Double d) {
            return ofFloat(d);
        }
        if (value instanceof List<?> list) {
            StringBuilder text = new StringBuilder("[");
            for (int i = 0; i < list.size(); i++) {
                text.append(i == 0 ? "" : ", ").append(of(list.get(i)));
            }
            return text.append(']').toString();
        }
        return String.valueOf(value);
    }
}
