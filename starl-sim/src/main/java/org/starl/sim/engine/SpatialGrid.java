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

    /** A new walk over this grid's robots near a point; each thread that queries has its own. */
    Walk walk() {
        return new Walk();
    }

    /**
     * The robots whose cell lies within a distance of a point, in cell then id order, one at a
     * time: {@code for (int robot = walk.from(x, y, r); robot >= 0; robot = walk.next())}.
     *
     * <p>A walk, not a visitor: the grid is queried by sensing, contact, closest approach and
     * the radio, and a visitor's one call site in the grid then sees as many kinds of lambda
     * and dispatches each robot visited through a virtual call the JIT cannot inline. Each
     * walk's loop is its caller's own: the way-point race of 256 Creates simulates 5 to 13 %
     * more per second so than with the visitor. A row's cells lie side by side in the members
     * array, so a walk is one stretch of it per row.
     */
    final class Walk {
        private int row;
        private int lastRow;
        private int firstColumn;
        private int lastColumn;
        private int member;
        private int rowEnd;

        private Walk() {
        }

        /** Starts a walk over the robots whose cell lies within {@code radiusMm} of (x, y): the first, or -1 if none. */
        int from(double x, double y, double radiusMm) {
            firstColumn = clamp((int) Math.floor((x - radiusMm - originX) / cellMm), columns);
            lastColumn = clamp((int) Math.floor((x + radiusMm - originX) / cellMm), columns);
            row = clamp((int) Math.floor((y - radiusMm - originY) / cellMm), rows);
            lastRow = clamp((int) Math.floor((y + radiusMm - originY) / cellMm), rows);
            member = cellStart[row * columns + firstColumn];
            rowEnd = cellStart[row * columns + lastColumn + 1];
            return next();
        }

        /** The walk's next robot, or -1 when it is over. */
        int next() {
            while (member == rowEnd) {
                if (row == lastRow) {
                    return -1;
                }
                row++;
                member = cellStart[row * columns + firstColumn];
                rowEnd = cellStart[row * columns + lastColumn + 1];
            }
            return members[member++];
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
