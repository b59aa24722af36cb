package org.starl.runtime.geom;

import java.util.List;
import org.starl.runtime.util.Lists;

/**
 * A vertical prism: a simple polygon in the plane (corners in order, either orientation),
 * extruded from {@code zMinMm} to {@code zMaxMm}.
 */
public record PrismObstacle(List<PlanarPoint> corners, double zMinMm, double zMaxMm) implements Obstacle {

    /** Copies the corners and checks there are at least three and that zMin ≤ zMax. */
    public PrismObstacle {
        corners = Lists.copyOf(corners);
        if (corners.size() < 3) {
            throw new IllegalArgumentException("a polygon needs at least 3 corners, has " + corners.size());
        }
        if (zMinMm > zMaxMm) {
            throw new IllegalArgumentException("prism zmin " + zMinMm + " exceeds zmax " + zMaxMm);
        }
    }

    @Override
    public double distanceMm(ItemPosition p, int dims) {
        double planar = contains(p.x(), p.y()) ? 0 : distanceToEdges(p.x(), p.y());
        if (dims == 2) {
            return planar;
        }
        double dz = p.z() < zMinMm ? zMinMm - p.z() : p.z() > zMaxMm ? p.z() - zMaxMm : 0;
        return Math.sqrt(planar * planar + dz * dz);
    }

    @Override
    public List<PlanarPoint> footprint() {
        return corners;
    }

    /** Even-odd rule; points on an edge count as inside (distance 0 either way). */
    boolean contains(double x, double y) {
        boolean inside = false;
        for (int i = 0, j = corners.size() - 1; i < corners.size(); j = i++) {
            PlanarPoint a = corners.get(i);
            PlanarPoint b = corners.get(j);
            if ((a.y() > y) != (b.y() > y)
                    && x < (b.x() - a.x()) * (y - a.y()) / (b.y() - a.y()) + a.x()) {
                inside = !inside;
            }
        }
        return inside;
    }

    private double distanceToEdges(double x, double y) {
        double best = Double.POSITIVE_INFINITY;
        for (int i = 0, j = corners.size() - 1; i < corners.size(); j = i++) {
            PlanarPoint a = corners.get(j);
            PlanarPoint b = corners.get(i);
            best = Math.min(best, Segments.planarDistanceMm(x, y, a.x(), a.y(), b.x(), b.y()));
        }
        return best;
    }
}
