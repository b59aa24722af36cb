package org.starl.sim.check;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.PriorityQueue;
import java.util.function.BiFunction;
import org.starl.runtime.geom.ItemPosition;

/**
 * Measures how close the robots of a trace came to each other ({@link GapReport}). The gap
 * between two robots is the distance between their centres less both radii: in space if either
 * is aerial (dims 3), else in the plane, as the simulator's contact rule measures; a ground
 * robot counts as at z = 0.
 *
 * <p>Each robot's position is its latest recorded fix: from its first fix on it stands where that
 * fix put it until the next (a robot that crashed has no more fixes and stays where it was, as
 * the simulator keeps it). The fixes of all robots are swept in time order; at each moment that
 * has fixes, every fix of that moment is applied first, then the gaps that can have changed,
 * those of the robots just fixed, are measured. So the figures are exact for piecewise-constant
 * positions and never mix a robot's new position with another's stale one at a shared moment.
 *
 * <p>Cost: a {@link MovingGrid} whose cells hold about one robot on average (never smaller than
 * two radii) finds a fixed robot's neighbours, and only robots that could beat the smallest gap
 * so far or overlap are looked at. For F fixes of n robots that is O(F log n) for the sweep plus
 * O(F k), k the robots in the cells near a fixed robot (a handful), after an O(n) first look;
 * memory O(n) beyond the trace and the overlaps found (cells: at most a few per robot).
 *
 * <p>Ties: of equal smallest gaps the earliest, then the pair with the lowest ids, is reported.
 */
public final class RobotGaps {
    private final Trace.RobotTrace[] robots;
    private final double[] x;
    private final double[] y;
    private final double[] z;
    private final boolean[] known;
    private final double largestRadiusMm;
    /** Per robot, the overlaps it is in now. */
    private final List<List<OpenOverlap>> open = new ArrayList<>();
    private final List<OpenOverlap> overlaps = new ArrayList<>();
    private final double endS;
    private MovingGrid grid;
    private double bestGapMm = Double.POSITIVE_INFINITY;
    private int bestA = -1;
    private int bestB = -1;
    private double bestS;

    private RobotGaps(Trace trace) {
        int n = trace.robots().size();
        this.robots = trace.robots().toArray(new Trace.RobotTrace[0]);
        this.x = new double[n];
        this.y = new double[n];
        this.z = new double[n];
        this.known = new boolean[n];
        this.endS = trace.endS();
        double largest = 0;
        for (Trace.RobotTrace robot : robots) {
            largest = Math.max(largest, robot.radiusMm());
            open.add(new ArrayList<>());
        }
        this.largestRadiusMm = largest;
    }

    /** The smallest gap and the overlaps of {@code trace}'s robots. */
    public static GapReport measure(Trace trace) {
        return new RobotGaps(trace).sweep();
    }

    /** One overlap being followed: which pair (indices into the trace's robots), since when, how deep. */
    private static final class OpenOverlap {
        final int a;
        final int b;
        final double startS;
        double endS = Double.NaN;
        double depthMm;
        double deepestS;

        OpenOverlap(int a, int b, double startS, double depthMm) {
            this.a = a;
            this.b = b;
            this.startS = startS;
            this.depthMm = depthMm;
            this.deepestS = startS;
        }
    }

    /** The next fix of one robot: its time, the robot's index and the fix's index in the robot's events. */
    private record Cursor(double t, int robot, int index) {
    }

    /** The index of robot {@code r}'s first position fix at or after {@code from} in its events, or -1. */
    private int nextFix(int r, int from) {
        List<Trace.Event> events = robots[r].events();
        for (int i = from; i < events.size(); i++) {
            if (events.get(i) instanceof Trace.Position) {
                return i;
            }
        }
        return -1;
    }

    private Cursor cursor(int r, int index) {
        return new Cursor(robots[r].events().get(index).t(), r, index);
    }

    private GapReport sweep() {
        grid = newGrid();
        PriorityQueue<Cursor> queue = new PriorityQueue<>(Comparator.comparingDouble(Cursor::t)
                .thenComparingInt(Cursor::robot));
        for (int r = 0; r < robots.length; r++) {
            int first = nextFix(r, 0);
            if (first >= 0) {
                queue.add(cursor(r, first));
            }
        }
        List<Integer> moved = new ArrayList<>();
        boolean[] movedNow = new boolean[robots.length];
        while (!queue.isEmpty()) {
            double t = queue.peek().t();
            moved.clear();
            while (!queue.isEmpty() && queue.peek().t() == t) {
                Cursor cursor = queue.poll();
                int r = cursor.robot();
                place(r, ((Trace.Position) robots[r].events().get(cursor.index())).position());
                if (!movedNow[r]) {
                    movedNow[r] = true;
                    moved.add(r);
                }
                int next = nextFix(r, cursor.index() + 1);
                if (next >= 0) {
                    queue.add(cursor(r, next));
                }
            }
            for (int r : moved) {
                movedNow[r] = false;
                measureAround(r, t);
            }
        }
        return report();
    }

    private MovingGrid newGrid() {
        double minX = Double.POSITIVE_INFINITY;
        double minY = Double.POSITIVE_INFINITY;
        double maxX = Double.NEGATIVE_INFINITY;
        double maxY = Double.NEGATIVE_INFINITY;
        int placed = 0;
        for (Trace.RobotTrace robot : robots) {
            boolean any = false;
            for (Trace.Event event : robot.events()) {
                if (event instanceof Trace.Position fix) {
                    minX = Math.min(minX, fix.position().x());
                    minY = Math.min(minY, fix.position().y());
                    maxX = Math.max(maxX, fix.position().x());
                    maxY = Math.max(maxY, fix.position().y());
                    any = true;
                }
            }
            placed += any ? 1 : 0;
        }
        if (placed == 0) {
            return new MovingGrid(0, 0, 0, 0, 1, robots.length);
        }
        return new MovingGrid(minX, minY, maxX, maxY, cellSizeMm(maxX - minX, maxY - minY, placed, largestRadiusMm),
                robots.length);
    }

    /**
     * The side of a grid cell for {@code robots} robots spread over {@code widthMm × heightMm}:
     * about one robot per cell, never smaller than an overlap needs (two of the largest radii),
     * and never so small that there would be more than {@link #cellLimit} cells, which a long,
     * thin spread (or one wild fix) would otherwise ask for.
     */
    static double cellSizeMm(double widthMm, double heightMm, int robots, double largestRadiusMm) {
        double cellMm = Math.max(Math.max(2 * largestRadiusMm, Math.sqrt(widthMm * heightMm / robots)), 1);
        while (cells(widthMm, heightMm, cellMm) > cellLimit(robots)) {
            cellMm *= 2;
        }
        return cellMm;
    }

    /** At most a few cells per robot. */
    static double cellLimit(int robots) {
        return 4.0 * robots + 1024;
    }

    /** How many cells a {@link MovingGrid} of {@code cellMm} over that spread has, at most. */
    static double cells(double widthMm, double heightMm, double cellMm) {
        return (widthMm / cellMm + 2) * (heightMm / cellMm + 2);
    }

    private void place(int r, ItemPosition p) {
        x[r] = p.x();
        y[r] = p.y();
        // A ground robot is on the floor, whatever its fix's z says.
        z[r] = robots[r].dims() == 3 ? p.z() : 0;
        known[r] = true;
        grid.place(r, x[r], y[r]);
    }

    /** Every gap of robot {@code r} that could be the smallest yet or an overlap, now that it moved. */
    private void measureAround(int r, double t) {
        List<OpenOverlap> stillOpen = open.get(r);
        List<OpenOverlap> seen = new ArrayList<>();
        // Centres closer than this in the plane can beat the smallest gap so far or overlap.
        double reachMm = Math.max(bestGapMm, 0) + robots[r].radiusMm() + largestRadiusMm;
        grid.forEachNear(x[r], y[r], reachMm, other -> {
            if (other == r || !known[other]) {
                return;
            }
            double gapMm = gap(r, other);
            int a = Math.min(r, other);
            int b = Math.max(r, other);
            offerSmallest(a, b, gapMm, t);
            if (gapMm < 0) {
                OpenOverlap overlap = find(stillOpen, a, b);
                if (overlap == null) {
                    overlap = new OpenOverlap(a, b, t, -gapMm);
                    overlaps.add(overlap);
                    open.get(a).add(overlap);
                    open.get(b).add(overlap);
                } else if (-gapMm > overlap.depthMm) {
                    overlap.depthMm = -gapMm;
                    overlap.deepestS = t;
                }
                seen.add(overlap);
            }
        });
        for (OpenOverlap overlap : List.copyOf(stillOpen)) {
            if (!seen.contains(overlap)) {
                overlap.endS = t;
                open.get(overlap.a).remove(overlap);
                open.get(overlap.b).remove(overlap);
            }
        }
    }

    private static OpenOverlap find(List<OpenOverlap> overlaps, int a, int b) {
        for (OpenOverlap overlap : overlaps) {
            if (overlap.a == a && overlap.b == b) {
                return overlap;
            }
        }
        return null;
    }

    private void offerSmallest(int a, int b, double gapMm, double t) {
        boolean better = gapMm < bestGapMm
                || gapMm == bestGapMm && t == bestS && (robots[a].id() < robots[bestA].id()
                || robots[a].id() == robots[bestA].id() && robots[b].id() < robots[bestB].id());
        if (better) {
            bestGapMm = gapMm;
            bestA = a;
            bestB = b;
            bestS = t;
        }
    }

    private double gap(int a, int b) {
        double dx = x[a] - x[b];
        double dy = y[a] - y[b];
        boolean inSpace = robots[a].dims() == 3 || robots[b].dims() == 3;
        double dz = inSpace ? z[a] - z[b] : 0;
        // The radii summed first, so that the gap of a pair does not depend on which of the two moved.
        return Math.sqrt(dx * dx + dy * dy + dz * dz) - (robots[a].radiusMm() + robots[b].radiusMm());
    }

    private GapReport report() {
        GapReport.Closest closest = bestA < 0 ? null
                : pair(bestA, bestB, (ia, ib) -> new GapReport.Closest(ia, ib, bestGapMm, bestS));
        List<GapReport.Overlap> list = new ArrayList<>();
        for (OpenOverlap o : overlaps) {
            boolean stillOpen = Double.isNaN(o.endS);
            list.add(pair(o.a, o.b, (ia, ib) -> new GapReport.Overlap(ia, ib, o.startS, stillOpen ? endS : o.endS,
                    stillOpen, o.depthMm, o.deepestS)));
        }
        list.sort(Comparator.comparingDouble(GapReport.Overlap::startS).thenComparingInt(GapReport.Overlap::robotA)
                .thenComparingInt(GapReport.Overlap::robotB));
        return new GapReport(closest, list);
    }

    /** Makes a value of a pair named by robot ids, the lower id first. */
    private <V> V pair(int a, int b, BiFunction<Integer, Integer, V> make) {
        int ia = robots[a].id();
        int ib = robots[b].id();
        return make.apply(Math.min(ia, ib), Math.max(ia, ib));
    }
}
