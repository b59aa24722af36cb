package org.starl.sim.plot;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * Where the time labels of the {@code doReachAvoid} calls go on the trajectories: a label is
 * placed only if its box, in the figure's pixels, keeps clear of every label placed before, so
 * that a program that calls often (a call every tenth of a second while it waits) does not
 * bury the figure under overlapping text; its call's marker is drawn all the same. Boxes are
 * kept in a grid of cells one label high, so each label is tried against its neighbours only
 * and the labels of a long run cost time in proportion to their number.
 */
final class CallLabels {
    /** A label's height and the width of one of its characters, pixels (10-point sans serif). */
    static final double LINE_PX = 12;
    static final double CHAR_PX = 6;
    /** The clear space kept round each label, pixels. */
    static final double GAP_PX = 3;

    private final double xLo;
    private final double yLo;
    private final double pxPerX;
    private final double pxPerY;
    private final Map<Long, List<double[]>> cells = new HashMap<>();
    private int placed;

    /**
     * Labels on a plot of {@code [xLo, xHi] × [yLo, yHi]} (data units, its axes' ranges) drawn in
     * about {@code widthPx × heightPx} pixels.
     */
    CallLabels(double xLo, double xHi, double yLo, double yHi, double widthPx, double heightPx) {
        this.xLo = xLo;
        this.yLo = yLo;
        this.pxPerX = widthPx / Math.max(1e-9, xHi - xLo);
        this.pxPerY = heightPx / Math.max(1e-9, yHi - yLo);
    }

    /**
     * True, and the label taken, if {@code text} with its lower left corner at ({@code x},
     * {@code y}) keeps clear of every label taken so far; false if it would overlap one.
     */
    boolean place(double x, double y, String text) {
        double left = (x - xLo) * pxPerX - GAP_PX;
        double bottom = (y - yLo) * pxPerY - GAP_PX;
        double[] box = {left, bottom, left + text.length() * CHAR_PX + 2 * GAP_PX, bottom + LINE_PX + 2 * GAP_PX};
        long c0 = cell(box[0]);
        long c1 = cell(box[2]);
        long r0 = cell(box[1]);
        long r1 = cell(box[3]);
        for (long c = c0; c <= c1; c++) {
            for (long r = r0; r <= r1; r++) {
                for (double[] other : cells.getOrDefault(key(c, r), List.of())) {
                    if (box[0] < other[2] && other[0] < box[2] && box[1] < other[3] && other[1] < box[3]) {
                        return false;
                    }
                }
            }
        }
        for (long c = c0; c <= c1; c++) {
            for (long r = r0; r <= r1; r++) {
                cells.computeIfAbsent(key(c, r), k -> new ArrayList<>()).add(box);
            }
        }
        placed++;
        return true;
    }

    /** Labels taken so far. */
    int placed() {
        return placed;
    }

    private static long cell(double px) {
        return (long) Math.floor(px / (LINE_PX + 2 * GAP_PX));
    }

    private static long key(long column, long row) {
        return column * 1_000_003L + row;
    }
}
