package org.starl.runtime.geom;

import java.util.List;

/**
 * One obstacle of an unsafe set, in the shapes of the scenario format: an axis-aligned box
 * or a vertical prism over a polygon.
 */
public sealed interface Obstacle permits BoxObstacle, PrismObstacle {

    /**
     * Distance in millimetres from {@code p} to the nearest point of this obstacle, 0 inside it.
     *
     * @param dims 3 to measure in space, 2 to measure in the plane (z ignored, as ground robots do)
     */
    double distanceMm(ItemPosition p, int dims);

    /** The obstacle's outline in the plane: the corners of its polygon, in order (either orientation). */
    List<PlanarPoint> footprint();
}
