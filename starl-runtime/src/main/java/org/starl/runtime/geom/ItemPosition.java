package org.starl.runtime.geom;

import java.util.Locale;

/**
 * A point in the common coordinate system, in millimetres: StarL's {@code ItemPosition}.
 * A value: assigning one copies it.
 */
public record ItemPosition(double x, double y, double z) {

    /** The origin, the zero value of {@code ItemPosition}. */
    public static final ItemPosition ORIGIN = new ItemPosition(0, 0, 0);

    /** A point on the ground plane (z = 0). */
    public static ItemPosition of(double x, double y) {
        return new ItemPosition(x, y, 0);
    }

    /** A copy with {@code x} replaced. */
    public ItemPosition withX(double newX) {
        return new ItemPosition(newX, y, z);
    }

    /** A copy with {@code y} replaced. */
    public ItemPosition withY(double newY) {
        return new ItemPosition(x, newY, z);
    }

    /** A copy with {@code z} replaced. */
    public ItemPosition withZ(double newZ) {
        return new ItemPosition(x, y, newZ);
    }

    /** Euclidean distance in 3D. */
    public double distance(ItemPosition other) {
        double dx = x - other.x;
        double dy = y - other.y;
        double dz = z - other.z;
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }

    /** Distance in the plane, ignoring z: how ground robots measure. */
    public double planarDistance(ItemPosition other) {
        double dx = x - other.x;
        double dy = y - other.y;
        return Math.sqrt(dx * dx + dy * dy);
    }

    /** {@code (x, y, z)} with the coordinates as StarL prints Floats. */
    @Override
    public String toString() {
        return "(" + StarlText.ofFloat(x) + ", " + StarlText.ofFloat(y) + ", " + StarlText.ofFloat(z) + ")";
    }

    /** Text for logs where a fixed precision reads better, e.g. {@code (1000.0, 250.5, 0.0)}. */
    public String format(int decimals) {
        String f = "%." + decimals + "f";
        return String.format(Locale.ROOT, "(" + f + ", " + f + ", " + f + ")", x, y, z);
    }
}
