package org.starl.runtime.plan;

import java.util.ArrayList;
import java.util.List;
import org.starl.runtime.geom.Angles;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacle;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.PlanarPoint;

/**
 * Way-point candidates around the convex corners of the obstacles' outlines, for pulling a
 * path taut: the shortest way around a polygon in the plane bends only at its corners, and a
 * robot must keep its clearance from them.
 *
 * <p>Around each convex corner the candidates fan from the outward normal of one edge to that
 * of the next, at most {@link #FAN_STEP_RAD} apart, at the distance that keeps the segment
 * between two neighbours {@code clearanceMm} (and a millimetre) from the corner. Reflex corners get none: a
 * shortest path never bends there.
 */
final class CornerCandidates {
    /** Largest angle between neighbouring candidates around one corner: 22.5°. */
    static final double FAN_STEP_RAD = Math.PI / 8;

    private CornerCandidates() {
    }

    /** The candidates around every obstacle of {@code unsafe}, each at every height of {@code heightsMm}. */
    static List<ItemPosition> around(Obstacles unsafe, double clearanceMm, double[] heightsMm) {
        List<ItemPosition> candidates = new ArrayList<>();
        for (Obstacle obstacle : unsafe.items()) {
            List<PlanarPoint> outline = obstacle.footprint();
            int n = outline.size();
            double orientation = Math.signum(signedArea(outline));
            for (int i = 0; i < n; i++) {
                PlanarPoint previous = outline.get((i + n - 1) % n);
                PlanarPoint corner = outline.get(i);
                PlanarPoint next = outline.get((i + 1) % n);
                fan(previous, corner, next, orientation, clearanceMm, heightsMm, candidates);
            }
        }
        return candidates;
    }

    private static void fan(PlanarPoint previous, PlanarPoint corner, PlanarPoint next, double orientation,
                            double clearanceMm, double[] heightsMm, List<ItemPosition> into) {
        double inX = corner.x() - previous.x();
        double inY = corner.y() - previous.y();
        double outX = next.x() - corner.x();
        double outY = next.y() - corner.y();
        double turn = inX * outY - inY * outX;
        if (orientation == 0 || turn * orientation <= 0) {
            return; // reflex or straight corner, or a degenerate outline
        }
        // Outward normals: to the right of each edge for a counter-clockwise outline, to the left otherwise.
        double fromAngle = Math.atan2(-inX * orientation, inY * orientation);
        double toAngle = Math.atan2(-outX * orientation, outY * orientation);
        double sweep = Angles.wrapByTurnsRad(toAngle - fromAngle);
        int steps = Math.max(1, (int) Math.ceil(Math.abs(sweep) / FAN_STEP_RAD));
        double step = sweep / steps;
        // The chord between neighbours comes closest to the corner at its middle; a millimetre more keeps it clear.
        double radius = (clearanceMm + 1) / Math.cos(step / 2);
        for (int k = 0; k <= steps; k++) {
            double angle = fromAngle + k * step;
            for (double z : heightsMm) {
                into.add(new ItemPosition(corner.x() + radius * Math.cos(angle), corner.y() + radius * Math.sin(angle), z));
            }
        }
    }

    private static double signedArea(List<PlanarPoint> outline) {
        double twice = 0;
        for (int i = 0, j = outline.size() - 1; i < outline.size(); j = i++) {
            twice += outline.get(j).x() * outline.get(i).y() - outline.get(i).x() * outline.get(j).y();
        }
        return twice / 2;
    }
}
