package org.starl.sim.scenario;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.starl.runtime.geom.ItemPosition;

/**
 * The robots placed so far, filed by square cells of the plane: asking which is near a point
 * looks at the cells around it only, so placing n robots costs about n lookups, not n².
 */
final class Occupancy {
    private final double cellMm;
    private final Map<Long, List<ItemPosition>> cells = new HashMap<>();

    /** Cells {@code cellMm} wide: best about the distance most questions ask about. */
    Occupancy(double cellMm) {
        if (!(cellMm > 0) || Double.isInfinite(cellMm)) {
            throw new IllegalArgumentException("a cell must be a positive finite width, not " + cellMm);
        }
        this.cellMm = cellMm;
    }

    void add(ItemPosition p) {
        cells.computeIfAbsent(key(cell(p.x()), cell(p.y())), k -> new ArrayList<>()).add(p);
    }

    /**
     * The first robot (in the order of the cells, then of placing) closer than {@code distanceMm}
     * to {@code p} in the plane, or null.
     */
    ItemPosition closerThan(ItemPosition p, double distanceMm) {
        long rings = (long) Math.ceil(distanceMm / cellMm);
        long cx = cell(p.x());
        long cy = cell(p.y());
        for (long x = cx - rings; x <= cx + rings; x++) {
            for (long y = cy - rings; y <= cy + rings; y++) {
                List<ItemPosition> here = cells.get(key(x, y));
                if (here != null) {
                    for (ItemPosition other : here) {
                        if (other.planarDistance(p) < distanceMm) {
                            return other;
                        }
                    }
                }
            }
        }
        return null;
    }

    private long cell(double coordinateMm) {
        return (long) Math.floor(coordinateMm / cellMm);
    }

    /** Distinct cells may share a key; that only puts more robots in one list, each still measured. */
    private static long key(long x, long y) {
        return x * 0x9E3779B97F4A7C15L ^ y;
    }
}
