package org.starl.runtime.plan;

import java.util.List;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.util.Lists;

/** What the planner concluded. */
public sealed interface PlanResult {

    /** Tree nodes grown to reach the conclusion. */
    int nodes();

    /**
     * A safe path: way-points for the tracker, the last one the target; simulated on the
     * platform's model from the start, the robot stays clear of the unsafe set throughout.
     *
     * @param lengthMm length of the polyline from the start through the way-points
     */
    record Found(List<ItemPosition> waypoints, double lengthMm, int nodes) implements PlanResult {
        /** Copies the way-points. */
        public Found {
            waypoints = Lists.copyOf(waypoints);
        }
    }

    /** No safe path was found; {@code reason} says why in words. */
    record GaveUp(String reason, int nodes) implements PlanResult {
    }
}
