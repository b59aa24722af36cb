package org.starl.runtime.geom;

import java.util.ArrayList;
import java.util.List;
import org.starl.runtime.util.Lists;

/**
 * The points within {@code radiusMm} of {@code center}: what StarL's {@code ball(p, r)} and
 * {@code column(p, r)} build, typically round another robot.
 *
 * <p>A ball is measured the way the robot that avoids it measures: in the plane for a ground
 * robot (so to it a ball is a disc, an unbounded vertical cylinder), in space for an aircraft
 * (a sphere). A column is measured in the plane whatever the robot: a vertical cylinder of
 * unbounded height, so that an aircraft keeps out of the air above a ground robot too.
 *
 * @param center   the centre, finite
 * @param radiusMm the radius, a finite number at least 0 (0 is the point itself)
 * @param column   true for a column (always planar), false for a ball (as the robot measures)
 */
public record RoundObstacle(ItemPosition center, double radiusMm, boolean column) implements Obstacle {
    /** Sides of the polygon {@link #footprint()} draws round the circle. */
    public static final int FOOTPRINT_SIDES = 16;

    /** Checks that the centre and the radius are finite and the radius not negative. */
    public RoundObstacle {
        if (!Double.isFinite(center.x()) || !Double.isFinite(center.y()) || !Double.isFinite(center.z())) {
            throw new IllegalArgumentException("the centre " + center + " of a round obstacle must be finite");
        }
        if (!(radiusMm >= 0) || Double.isInfinite(radiusMm)) {
            throw new IllegalArgumentException("the radius of a round obstacle must be a finite number >= 0, not "
                    + radiusMm);
        }
    }

    /** A ball: measured in the plane by ground robots, in space by aircraft. */
    public static RoundObstacle ball(ItemPosition center, double radiusMm) {
        return new RoundObstacle(center, radiusMm, false);
    }

    /** A column: an unbounded vertical cylinder, measured in the plane by every robot. */
    public static RoundObstacle column(ItemPosition center, double radiusMm) {
        return new RoundObstacle(center, radiusMm, true);
    }

    @Override
    public double distanceMm(ItemPosition p, int dims) {
        double fromCenter = column || dims == 2 ? center.planarDistance(p) : center.distance(p);
        return Math.max(0, fromCenter - radiusMm);
    }

    /**
     * A regular polygon of {@value #FOOTPRINT_SIDES} sides circumscribed about the circle of
     * radius {@code radiusMm} round the centre (counter-clockwise): it contains the circle, so
     * that a way round the polygon's corners keeps at least as clear of the obstacle.
     */
    @Override
    public List<PlanarPoint> footprint() {
        // The corners of a circumscribed polygon lie farther out than its edges touch the circle.
        double cornerRadius = radiusMm / Math.cos(Math.PI / FOOTPRINT_SIDES);
        List<PlanarPoint> corners = new ArrayList<>(FOOTPRINT_SIDES);
        for (int k = 0; k < FOOTPRINT_SIDES; k++) {
            double angle = 2 * Math.PI * k / FOOTPRINT_SIDES;
            corners.add(new PlanarPoint(center.x() + cornerRadius * Math.cos(angle),
                    center.y() + cornerRadius * Math.sin(angle)));
        }
        return Lists.copyOf(corners);
    }
}
