package org.starl.runtime.geom;

import java.util.List;
import org.starl.runtime.util.Lists;

/** An axis-aligned box from {@code min} to {@code max} (each coordinate of min at most that of max). */
public record BoxObstacle(ItemPosition min, ItemPosition max) implements Obstacle {

    /** Checks that the corners are ordered. */
    public BoxObstacle {
        if (min.x() > max.x() || min.y() > max.y() || min.z() > max.z()) {
            throw new IllegalArgumentException("box min " + min + " exceeds max " + max + " in some coordinate");
        }
    }

    @Override
    public double distanceMm(ItemPosition p, int dims) {
        double dx = gap(p.x(), min.x(), max.x());
        double dy = gap(p.y(), min.y(), max.y());
        double dz = dims == 2 ? 0 : gap(p.z(), min.z(), max.z());
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }

    @Override
    public List<PlanarPoint> footprint() {
        return Lists.of(new PlanarPoint(min.x(), min.y()), new PlanarPoint(max.x(), min.y()),
                new PlanarPoint(max.x(), max.y()), new PlanarPoint(min.x(), max.y()));
    }

    private static double gap(double v, double lo, double hi) {
        return v < lo ? lo - v : v > hi ? v - hi : 0;
    }
}
