package org.starl.sim.view;

import java.util.ArrayList;
import java.util.List;
import org.starl.runtime.geom.ItemPosition;

/**
 * A robot's recent path for the live view: a point every {@value #SPACING_MM} mm travelled,
 * at most {@value #MAX_POINTS} of them, so that copying it into every snapshot stays cheap.
 */
final class Trail {
    static final double SPACING_MM = 20;
    static final int MAX_POINTS = 1500;
    private final ArrayList<ItemPosition> points = new ArrayList<>();

    void add(ItemPosition p) {
        if (!points.isEmpty() && points.get(points.size() - 1).distance(p) < SPACING_MM) {
            return;
        }
        if (points.size() == MAX_POINTS) {
            // Drop every other point of the older half, so the trail thins rather than shortens.
            List<ItemPosition> older = new ArrayList<>(points.subList(0, MAX_POINTS / 2));
            List<ItemPosition> newer = new ArrayList<>(points.subList(MAX_POINTS / 2, MAX_POINTS));
            points.clear();
            for (int i = 0; i < older.size(); i += 2) {
                points.add(older.get(i));
            }
            points.addAll(newer);
        }
        points.add(p);
    }

    List<ItemPosition> copy() {
        return List.copyOf(points);
    }
}
