package org.starl.runtime.geom;

import java.util.List;

/**
 * One obstacle of an unsafe set, in the shapes of the scenario format: an axis-aligned box,
 * a vertical prism over a polygon, or a round obstacle (a ball or a column round a point,
 * what a program builds round another robot).
 */
public sealed interface Obstacle permits BoxObstacle, PrismObstacle, RoundObstacle {

    /**
     * Distance in millimetres from {@code p} to the nearest point of this obstacle, 0 inside it.
     * A distance: it changes by no more than {@code p} moves (measured as {@code dims} says), which
     * lets the planner's simulations skip measuring it far from every obstacle.
     *
     * @param dims 3 to measure in space, 2 to measure in the plane (z ignored, as ground robots do)
     */
    double distanceMm(ItemPosition p, int dims);

    /**
     * The obstacle's outline in the plane: the corners of a polygon, in order (either
     * orientation), that contains the obstacle's shadow on the plane. The planner fans its
     * candidate way-points round these corners; plots draw it.
     */
    List<PlanarPoint> footprint();
}
