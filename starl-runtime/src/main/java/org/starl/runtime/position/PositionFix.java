package org.starl.runtime.position;

import java.util.Locale;
import org.starl.runtime.geom.ItemPosition;

/**
 * One line of the position feed: {@code name x y z yawDeg}, millimetres and degrees,
 * separated by spaces or tabs (docs/deployment.md).
 *
 * @param name     the tracked body's name, as the localisation server calls it
 * @param position where it is, millimetres
 * @param yawRad   its heading, radians counter-clockwise from +x
 */
public record PositionFix(String name, ItemPosition position, double yawRad) {

    /** The fix in {@code line}, or null if the line is not five fields with four finite numbers. */
    public static PositionFix parse(String line) {
        String[] fields = line.trim().split("[ \t]+");
        if (fields.length != 5 || fields[0].isEmpty()) {
            return null;
        }
        double[] numbers = new double[4];
        for (int i = 0; i < 4; i++) {
            try {
                numbers[i] = Double.parseDouble(fields[i + 1]);
            } catch (NumberFormatException e) {
                return null;
            }
            if (Double.isNaN(numbers[i]) || Double.isInfinite(numbers[i])) {
                return null;
            }
        }
        return new PositionFix(fields[0], new ItemPosition(numbers[0], numbers[1], numbers[2]),
                Math.toRadians(numbers[3]));
    }

    /** The line for this fix, as a localisation server sends it. */
    public String format() {
        return String.format(Locale.ROOT, "%s %.1f %.1f %.1f %.2f", name, position.x(), position.y(), position.z(),
                Math.toDegrees(yawRad));
    }
}
