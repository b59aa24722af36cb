package org.starl.runtime.program;

import java.util.List;
import org.starl.runtime.error.StarlRuntimeError;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacle;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.RoundObstacle;
import org.starl.runtime.geom.StarlText;
import org.starl.runtime.util.Lists;

/**
 * The context-free built-ins of StarL (math, {@code dist}, {@code point}, unsafe sets, text), as static
 * methods so that generated code can call them by their StarL names after
 * {@code import static org.starl.runtime.program.Builtins.*}.
 */
public final class Builtins {
    private Builtins() {
    }

    /** {@code dist(p, q)}: Euclidean distance in space (x, y and z), millimetres. */
    public static double dist(ItemPosition p, ItemPosition q) {
        return p.distance(q);
    }

    /** {@code planarDist(p, q)}: distance in the plane (x and y; z ignored), millimetres. */
    public static double planarDist(ItemPosition p, ItemPosition q) {
        return p.planarDistance(q);
    }

    /**
     * {@code ball(p, r)}: the points within {@code r} mm of {@code p}, measured as the robot that
     * avoids them measures (a disc to a ground robot, a sphere to an aircraft).
     *
     * @throws StarlRuntimeError if {@code p} is not finite or {@code r} is not a finite number at least 0
     */
    public static Obstacles ball(ItemPosition p, double r) {
        checkRound("ball", p, r);
        return new Obstacles(Lists.<Obstacle>of(RoundObstacle.ball(p, r)));
    }

    /**
     * {@code column(p, r)}: the vertical cylinder of radius {@code r} mm round {@code p}, of
     * unbounded height: measured in the plane by every robot.
     *
     * @throws StarlRuntimeError if {@code p} is not finite or {@code r} is not a finite number at least 0
     */
    public static Obstacles column(ItemPosition p, double r) {
        checkRound("column", p, r);
        return new Obstacles(Lists.<Obstacle>of(RoundObstacle.column(p, r)));
    }

    private static void checkRound(String name, ItemPosition p, double r) {
        if (!(r >= 0) || Double.isInfinite(r)) {
            throw new StarlRuntimeError(name + "(p, r): the radius r must be a finite number >= 0, not " + str(r));
        }
        if (!Double.isFinite(p.x()) || !Double.isFinite(p.y()) || !Double.isFinite(p.z())) {
            throw new StarlRuntimeError(name + "(p, r): the centre p must be a finite position, not " + p);
        }
    }

    /** {@code union(U, V)}: the points of either unsafe set. */
    public static Obstacles union(Obstacles u, Obstacles v) {
        return u.union(v);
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
