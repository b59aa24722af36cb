package org.starl.sim.engine;

import java.util.Arrays;

/**
 * Robots bucketed by planar position in square cells: neighbour and range queries without
 * looking at every pair. Rebuilt from scratch when positions change (cheap: one pass).
 */
final class SpatialGrid {
    private final double cellMm;
    private final double originX;
    private final double originY;
    private final int columns;
    private final int rows;
    private final int[] cellStart;
    private final int[] fill;
    private int[] members;
    private int[] cellOf;

    SpatialGrid(double minX, double minY, double maxX, double maxY, double cellMm, int capacity) {
        this.cellMm = cellMm;
        this.originX = minX;
        this.originY = minY;
        this.columns = Math.max(1, (int) Math.ceil((maxX - minX) / cellMm) + 1);
        this.rows = Math.max(1, (int) Math.ceil((maxY - minY) / cellMm) + 1);
        this.cellStart = new int[columns * rows + 1];
        this.fill = new int[columns * rows + 1];
        this.members = new int[capacity];
        this.cellOf = new int[capacity];
    }

    /** Buckets robots 0..count-1 at (x[i], y[i]); those with {@code present[i]} false are left out. */
    void rebuild(double[] x, double[] y, boolean[] present, int count) {
        if (members.length < count) {
            members = new int[count];
            cellOf = new int[count];
        }
        Arrays.fill(cellStart, 0);
        for (int i = 0; i < count; i++) {
            cellOf[i] = present[i] ? cell(x[i], y[i]) : -1;
            if (cellOf[i] >= 0) {
                cellStart[cellOf[i] + 1]++;
            }
        }
        for (int c = 0; c < columns * rows; c++) {
            cellStart[c + 1] += cellStart[c];
        }
        System.arraycopy(cellStart, 0, fill, 0, cellStart.length);
        // Robots in id order within a cell, so queries visit them deterministically.
        for (int i = 0; i < count; i++) {
            if (cellOf[i] >= 0) {
                members[fill[cellOf[i]]++] = i;
            }
        }
    }

    /** Calls {@code visitor} with every robot whose cell lies within {@code radiusMm} of (x, y), in cell then id order. */
    void forEachNear(double x, double y, double radiusMm, java.util.function.IntConsumer visitor) {
        int c0 = clamp((int) Math.floor((x - radiusMm - originX) / cellMm), columns);
        int c1 = clamp((int) Math.floor((x + radiusMm - originX) / cellMm), columns);
        int r0 = clamp((int) Math.floor((y - radiusMm - originY) / cellMm), rows);
        int r1 = clamp((int) Math.floor((y + radiusMm - originY) / cellMm), rows);
        for (int r = r0; r <= r1; r++) {
            for (int c = c0; c <= c1; c++) {
                int cell = r * columns + c;
                for (int k = cellStart[cell]; k < cellStart[cell + 1]; k++) {
                    visitor.accept(members[k]);
                }
            }
        }
    }

    private int cell(double x, double y) {
        int c = clamp((int) Math.floor((x - originX) / cellMm), columns);
        int r = clamp((int) Math.floor((y - originY) / cellMm), rows);
        return r * columns + c;
    }

    private static int clamp(int index, int size) {
        return Math.max(0, Math.min(size - 1, index));
    }
}
