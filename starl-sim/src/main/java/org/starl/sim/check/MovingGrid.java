package org.starl.sim.check;

import java.util.Arrays;
import java.util.function.IntConsumer;

/**
 * Robots bucketed by planar position in square cells, moved one at a time as their fixes
 * arrive (a doubly linked list per cell, so a move costs O(1)): neighbour queries without
 * looking at every pair. A position outside the bounds given falls into the nearest edge cell.
 */
final class MovingGrid {
    private static final int NONE = -1;

    private final double cellMm;
    private final double originX;
    private final double originY;
    private final int columns;
    private final int rows;
    private final int[] head;
    private final int[] next;
    private final int[] previous;
    private final int[] cellOf;

    MovingGrid(double minX, double minY, double maxX, double maxY, double cellMm, int robots) {
        this.cellMm = cellMm;
        this.originX = minX;
        this.originY = minY;
        this.columns = Math.max(1, (int) Math.ceil((maxX - minX) / cellMm) + 1);
        this.rows = Math.max(1, (int) Math.ceil((maxY - minY) / cellMm) + 1);
        this.head = new int[Math.multiplyExact(columns, rows)];
        this.next = new int[robots];
        this.previous = new int[robots];
        this.cellOf = new int[robots];
        Arrays.fill(head, NONE);
        Arrays.fill(cellOf, NONE);
    }

    /** Puts robot {@code robot} at (x, y): into the grid the first time, into another cell if it moved to one. */
    void place(int robot, double x, double y) {
        int cell = row(y) * columns + column(x);
        int old = cellOf[robot];
        if (old == cell) {
            return;
        }
        if (old != NONE) {
            if (previous[robot] != NONE) {
                next[previous[robot]] = next[robot];
            } else {
                head[old] = next[robot];
            }
            if (next[robot] != NONE) {
                previous[next[robot]] = previous[robot];
            }
        }
        previous[robot] = NONE;
        next[robot] = head[cell];
        if (head[cell] != NONE) {
            previous[head[cell]] = robot;
        }
        head[cell] = robot;
        cellOf[robot] = cell;
    }

    /** Calls {@code visitor} with every placed robot whose cell lies within {@code radiusMm} of (x, y). */
    void forEachNear(double x, double y, double radiusMm, IntConsumer visitor) {
        int c0 = column(x - radiusMm);
        int c1 = column(x + radiusMm);
        int r0 = row(y - radiusMm);
        int r1 = row(y + radiusMm);
        for (int r = r0; r <= r1; r++) {
            for (int c = c0; c <= c1; c++) {
                for (int robot = head[r * columns + c]; robot != NONE; robot = next[robot]) {
                    visitor.accept(robot);
                }
            }
        }
    }

    private int column(double x) {
        return clamp(Math.floor((x - originX) / cellMm), columns);
    }

    private int row(double y) {
        return clamp(Math.floor((y - originY) / cellMm), rows);
    }

    private static int clamp(double index, int size) {
        // Compared as doubles, so that an infinite radius clamps instead of overflowing.
        return index <= 0 ? 0 : index >= size - 1 ? size - 1 : (int) index;
    }
}
