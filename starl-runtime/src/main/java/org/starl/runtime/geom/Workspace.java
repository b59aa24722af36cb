package org.starl.runtime.geom;

/**
 * Where a robot may be: the axis-aligned bounds of its world, and how distances are measured
 * there — in the plane ({@code dims} 2, ground robots) or in space ({@code dims} 3).
 */
public record Workspace(ItemPosition min, ItemPosition max, int dims) {

    /** Checks the bounds and the dimension. */
    public Workspace {
        if (dims != 2 && dims != 3) {
            throw new IllegalArgumentException("a workspace has 2 or 3 dimensions, not " + dims);
        }
        if (min.x() >= max.x() || min.y() >= max.y() || min.z() > max.z()) {
            throw new IllegalArgumentException("workspace min " + min + " is not below max " + max);
        }
    }

    /** The same bounds measured with another dimension. */
    public Workspace withDims(int newDims) {
        return new Workspace(min, max, newDims);
    }

    /** Distance between two points as this workspace measures it. */
    public double distance(ItemPosition a, ItemPosition b) {
        return dims == 2 ? a.planarDistance(b) : a.distance(b);
    }

    /** Distance from a point to an unsafe set as this workspace measures it (infinite for the empty set). */
    public double distance(ItemPosition p, Obstacles unsafe) {
        return unsafe.distanceMm(p, dims);
    }

    /**
     * How far {@code p} is inside the world's sides (its x and y bounds: the walls of the
     * room), mm; negative outside. The floor and ceiling do not count: aircraft land.
     */
    public double sideClearanceMm(ItemPosition p) {
        return Math.min(Math.min(p.x() - min.x(), max.x() - p.x()), Math.min(p.y() - min.y(), max.y() - p.y()));
    }

    /** True if {@code p} lies inside the bounds (z ignored in the plane). */
    public boolean contains(ItemPosition p) {
        boolean planar = p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y();
        return planar && (dims == 2 || (p.z() >= min.z() && p.z() <= max.z()));
    }
}
