package org.starl.runtime.plan;

import org.starl.runtime.geom.Clearance;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;

/**
 * The segments that keep {@code clearanceMm} from {@code unsafe} all along
 * ({@link Clearance#segmentClear}). A point nearer than that is the end of none of them, so a
 * shortest-path search forbids its segments without testing them: a target a standing robot
 * crowds would otherwise cost a search for every segment into it.
 */
record ClearSegments(Obstacles unsafe, int dims, double clearanceMm) implements LazyShortestPath.SegmentTest {
    @Override
    public boolean allows(ItemPosition from, ItemPosition to) {
        return Clearance.segmentClear(from, to, unsafe, dims, clearanceMm);
    }

    /** Exactly when {@link Clearance#segmentClear} refuses every segment from or to the point at its first test. */
    @Override
    public boolean admits(ItemPosition point) {
        return unsafe.isEmpty() || !(unsafe.distanceMm(point, dims) < clearanceMm);
    }
}
