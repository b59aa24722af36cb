package org.starl.runtime.program;

import java.util.List;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.StarlText;

/**
 * The context-free built-ins of StarL (math, {@code dist}, {@code point}, text), as static
 * methods so that generated code can call them by their StarL names after
 * {@code import static org.starl.runtime.program.Builtins.*}.
 */
public final class Builtins {
    private Builtins() {
    }

    /** {@code dist(p, q)}: Euclidean distance in millimetres. */
    public static double dist(ItemPosition p, ItemPosition q) {
        return p.distance(q);
    }

    /** {@code point(x, y, z)}. */
    public static ItemPosition point(double x, double y, double z) {
        return new ItemPosition(x, y, z);
    }

    /** {@code point(x, y)}: z = 0. */
    public static ItemPosition point(double x, double y) {
        return new ItemPosition(x, y, 0);
    }

    /** {@code sqrt(x)}. */
    public static double sqrt(double x) {
        return Math.sqrt(x);
    }

    /** {@code abs(x)} of a Float. */
    public static double abs(double x) {
        return Math.abs(x);
    }

    /** {@code abs(x)} of an Int. */
    public static long abs(long x) {
        return Math.abs(x);
    }

    /** {@code min(a, b)} of Floats. */
    public static double min(double a, double b) {
        return Math.min(a, b);
    }

    /** {@code min(a, b)} of Ints. */
    public static long min(long a, long b) {
        return Math.min(a, b);
    }

    /** {@code max(a, b)} of Floats. */
    public static double max(double a, double b) {
        return Math.max(a, b);
    }

    /** {@code max(a, b)} of Ints. */
    public static long max(long a, long b) {
        return Math.max(a, b);
    }

    /** {@code sin(x)}, x in radians. */
    public static double sin(double x) {
        return Math.sin(x);
    }

    /** {@code cos(x)}, x in radians. */
    public static double cos(double x) {
        return Math.cos(x);
    }

    /** {@code atan2(y, x)} in radians. */
    public static double atan2(double y, double x) {
        return Math.atan2(y, x);
    }

    /** {@code floor(x)}. */
    public static double floor(double x) {
        return Math.floor(x);
    }

    /** {@code ceil(x)}. */
    public static double ceil(double x) {
        return Math.ceil(x);
    }

    /** A value as StarL writes it in string concatenation and {@code log}. */
    public static String str(Object value) {
        return StarlText.of(value);
    }

    /** A Float as StarL writes it (avoids boxing in generated concatenations). */
    public static String str(double value) {
        return StarlText.ofFloat(value);
    }

    /**
     * {@code xs[i]} with a StarL error message when {@code i} is out of range.
     *
     * @throws StarlRuntimeError if {@code i} is not in 0 .. size-1
     */
    public static <T> T at(List<T> list, long index, String what) {
        checkIndex(list, index, what);
        return list.get((int) index);
    }

    /** {@code xs[i] = v} with a StarL error message when {@code i} is out of range. */
    public static <T> void setAt(List<T> list, long index, T value, String what) {
        checkIndex(list, index, what);
        list.set((int) index, value);
    }

    /** {@code xs.remove(i)} with a StarL error message when {@code i} is out of range. */
    public static <T> void removeAt(List<T> list, long index, String what) {
        checkIndex(list, index, what);
        list.remove((int) index);
    }

    private static void checkIndex(List<?> list, long index, String what) {
        if (index < 0 || index >= list.size()) {
            throw new StarlRuntimeError("index " + index + " is out of range for " + what
                    + " (size " + list.size() + ")");
        }
    }

    /** Integer division and remainder as StarL defines them, with a StarL error for division by zero. */
    public static long div(long a, long b) {
        if (b == 0) {
            throw new StarlRuntimeError("integer division by zero");
        }
        return a / b;
    }

    /** {@code a % b} on Ints, with a StarL error for division by zero. */
    public static long mod(long a, long b) {
        if (b == 0) {
            throw new StarlRuntimeError("integer remainder by zero");
        }
        return a % b;
    }
}
