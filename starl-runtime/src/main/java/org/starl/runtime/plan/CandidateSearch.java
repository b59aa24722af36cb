package org.starl.runtime.plan;

import java.util.Arrays;

/**
 * The A* searches of one {@link LazyShortestPath}: from point 0 to point n-1 of a dense graph
 * over the segments not forbidden, each point's estimate its way so far plus its straight
 * distance to n-1 (from the lengths): never more than any way on, all of them polylines.
 *
 * <p>The lazy search runs this again each time it forbids segments of the path found, and
 * each run takes up the last where the first segment forbidden since was relaxed, not from
 * the start: up to that step the new run would settle the same points in the same order and
 * relax the same segments, since none of them is one it forbade. What that step and the
 * later ones relaxed is undone from a log of each fall of a way (the point, its way and
 * predecessor before). So each run returns, to the point, what a new search over the same
 * segments would, ties included. In a long race of 256 Creates run into its jam, where a
 * plan's graph is some 200 corners and its lazy search some 140 runs, the searches' passes over
 * a point fell from 2.1 to 0.45 billion and their time from 2.6–2.8 s to 1.8–1.9 s.
 *
 * <p>The next point to settle is found by a scan, not a heap: the graph is dense, so nearly
 * every point's way falls as each point settles, and a heap would take an entry for each fall
 * (tried: in that race the profile gave its entries as long as all the rest of the search).
 * The scan is the relaxation's own pass, over the points not yet settled only, kept in a
 * list: the least estimate after a point's segments is the next to settle, ties to the lowest
 * index, as a scan of every point in order would pick.
 */
final class CandidateSearch {
    /** The step of a point not settled. */
    private static final int NOT_SETTLED = Integer.MAX_VALUE;

    private final int n;
    private final byte[] known;
    private final double[] length;

    private final double[] distance;
    private final double[] estimate;
    private final int[] previous;

    /** The points not yet settled, in no order, and where each of them is in that list. */
    private final int[] unsettled;
    private final int[] slot;
    private int unsettledCount;

    /** The points settled, in order (none before the first run); each point's step in it, or {@link #NOT_SETTLED}. */
    private final int[] settledInOrder;
    private final int[] stepOf;
    private int steps;
    /** Where in the log each step's relaxations begin. */
    private final int[] logFromStep;

    /** Each fall of a way, with the way and predecessor it fell from. */
    private int[] loggedPoint;
    private double[] loggedDistance;
    private int[] loggedPrevious;
    private int logSize;

    /** The first step a segment forbidden since the last run was relaxed at, or {@link #NOT_SETTLED}. */
    private int resumeStep = NOT_SETTLED;

    /**
     * A search over the points {@code 0} to {@code n - 1} whose segment from i to j is
     * {@code known[i * n + j]} ({@link LazyShortestPath#FORBIDDEN} or not) and
     * {@code length[i * n + j]} long. Both tables are shared, not copied: a segment is forbidden
     * only through {@link #forbid}.
     */
    CandidateSearch(int n, byte[] known, double[] length) {
        this.n = n;
        this.known = known;
        this.length = length;
        distance = new double[n];
        estimate = new double[n];
        previous = new int[n];
        unsettled = new int[n];
        slot = new int[n];
        settledInOrder = new int[n];
        stepOf = new int[n];
        logFromStep = new int[n];
        loggedPoint = new int[4 * n];
        loggedDistance = new double[4 * n];
        loggedPrevious = new int[4 * n];
        Arrays.fill(stepOf, NOT_SETTLED);
    }

    /** Forbids the segment between {@code a} and {@code b}, both ways. */
    void forbid(int a, int b) {
        known[a * n + b] = LazyShortestPath.FORBIDDEN;
        known[b * n + a] = LazyShortestPath.FORBIDDEN;
        // The segment was relaxed when the first of its ends settled, if either did.
        resumeStep = Math.min(resumeStep, Math.min(stepOf[a], stepOf[b]));
    }

    /**
     * Each point's predecessor on the shortest way to point n-1 over the segments not
     * forbidden, or null if n-1 is cut off. The array is this search's own: it changes with the
     * next run.
     */
    int[] run() {
        int u;
        if (steps == 0) {
            u = start();
        } else {
            // With nothing forbidden where the last run went, this one ends as that did: in its last step.
            u = rewindTo(Math.min(resumeStep, steps - 1));
        }
        resumeStep = NOT_SETTLED;
        if (estimate[u] == Double.POSITIVE_INFINITY) {
            return null; // only point 0, with no estimate: the target is infinitely far
        }
        int last = n - 1;
        while (u != last) {
            int row = u * n;
            int next = -1;
            double nextEstimate = Double.POSITIVE_INFINITY;
            for (int k = 0; k < unsettledCount; k++) {
                int v = unsettled[k];
                double through = distance[u] + length[row + v];
                if (through < distance[v] && known[row + v] != LazyShortestPath.FORBIDDEN) {
                    log(v);
                    distance[v] = through;
                    estimate[v] = through + length[v * n + last];
                    previous[v] = u;
                }
                double vEstimate = estimate[v];
                if (vEstimate < nextEstimate || vEstimate == nextEstimate && v < next) {
                    next = v;
                    nextEstimate = vEstimate;
                }
            }
            if (next < 0) {
                return null;
            }
            u = next;
            settle(u);
        }
        return previous;
    }

    /** Sets up the first run: point 0 settled, the only one with a way yet. */
    private int start() {
        Arrays.fill(distance, Double.POSITIVE_INFINITY);
        Arrays.fill(estimate, Double.POSITIVE_INFINITY);
        Arrays.fill(previous, -1);
        for (int i = 0; i < n; i++) {
            unsettled[i] = i;
            slot[i] = i;
        }
        unsettledCount = n;
        steps = 0;
        logSize = 0;
        distance[0] = 0;
        estimate[0] = length[n - 1];
        settle(0);
        return 0;
    }

    /**
     * Undoes the relaxations of {@code step} and after, and the points settled after it: the
     * state of a new search just after it settled the point of {@code step}, which it returns.
     */
    private int rewindTo(int step) {
        int last = n - 1;
        int from = logFromStep[step];
        for (int i = logSize - 1; i >= from; i--) {
            int v = loggedPoint[i];
            distance[v] = loggedDistance[i];
            // The same sum as when the way was this, so the same estimate to the bit.
            estimate[v] = distance[v] + length[v * n + last];
            previous[v] = loggedPrevious[i];
        }
        logSize = from;
        for (int s = steps - 1; s > step; s--) {
            int v = settledInOrder[s];
            stepOf[v] = NOT_SETTLED;
            slot[v] = unsettledCount;
            unsettled[unsettledCount++] = v;
        }
        steps = step + 1;
        return settledInOrder[step];
    }

    private void settle(int u) {
        int moved = unsettled[--unsettledCount];
        unsettled[slot[u]] = moved;
        slot[moved] = slot[u];
        stepOf[u] = steps;
        logFromStep[steps] = logSize;
        settledInOrder[steps++] = u;
    }

    private void log(int v) {
        if (logSize == loggedPoint.length) {
            int capacity = 2 * logSize;
            loggedPoint = Arrays.copyOf(loggedPoint, capacity);
            loggedDistance = Arrays.copyOf(loggedDistance, capacity);
            loggedPrevious = Arrays.copyOf(loggedPrevious, capacity);
        }
        loggedPoint[logSize] = v;
        loggedDistance[logSize] = distance[v];
        loggedPrevious[logSize] = previous[v];
        logSize++;
    }
}
