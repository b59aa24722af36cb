package org.starl.runtime.plan;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.List;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Workspace;

/**
 * The shortest polyline from the first of some points to the last through any of the others,
 * using only the segments a test accepts. Lazy: it finds the shortest path as if every segment
 * were allowed, tests that path's untested segments, forbids those that fail and searches
 * again. Segment tests (swept clearance) are the expensive part, and this way only the few on
 * candidate paths are made, not all n².
 *
 * <p>Each search is an A* over all the points, guided by the straight distance to the last. In
 * a large graph (the corners round a few robots standing near a plan's target: some 200 points)
 * a search costs more than a test, so every untested segment of a path is tested at once, not
 * only up to the first that fails: on a 64-robot race run into its jam, a fifth fewer searches
 * for an eighth more tests, and A* scans less than a third of the rows Dijkstra did. Both give
 * the same paths as Dijkstra stopping at the first failure: the shortest allowed one, up to
 * ties of length.
 */
final class LazyShortestPath {
    /** A test of the straight segment from one point to another. */
    interface SegmentTest {
        boolean allows(ItemPosition from, ItemPosition to);

        /**
         * False for a point that no segment this test allows starts or ends at: its segments
         * are forbidden untested. A search from or to such a point ends at once, where testing
         * its segments one search at a time would take a search per other point, each of them
         * a pass over all the points.
         */
        default boolean admits(ItemPosition point) {
            return true;
        }
    }

    private static final byte UNKNOWN = 0;
    private static final byte ALLOWED = 1;
    private static final byte FORBIDDEN = 2;

    private LazyShortestPath() {
    }

    /**
     * The points of the shortest allowed path from {@code points[0]} to the last point, both
     * included, or null if there is none within {@code maxSearches} searches.
     */
    static List<ItemPosition> find(List<ItemPosition> points, Workspace workspace, SegmentTest test, int maxSearches) {
        return find(points, 0, null, null, workspace, test, maxSearches);
    }

    /**
     * {@link #find(List, Workspace, SegmentTest, int)}, where the {@code corners.size()} points
     * from {@code points[cornersFrom]} on are {@code corners}' own, in its order: the segments
     * between them that it tested ahead are known, and not tested again, and a corner whose
     * {@code usable} entry is false is as if it were not there (no path passes it). {@code corners}
     * may be null, and {@code usable} null for every corner usable.
     */
    static List<ItemPosition> find(List<ItemPosition> points, int cornersFrom, CornerGraph corners, boolean[] usable,
                                   Workspace workspace, SegmentTest test, int maxSearches) {
        int n = points.size();
        byte[] known = new byte[n * n];
        double[] length = new double[n * n];
        int cornersTo = corners == null ? cornersFrom : cornersFrom + corners.size();
        boolean testedAhead = corners != null && corners.testedAhead();
        // Each point's index among the corners (-1: not one), and whether a path may pass it: not an
        // unusable corner, nor one the test does not admit.
        int[] cornerIndex = new int[n];
        boolean[] passable = new boolean[n];
        for (int i = 0; i < n; i++) {
            cornerIndex[i] = i >= cornersFrom && i < cornersTo ? i - cornersFrom : -1;
            passable[i] = (cornerIndex[i] < 0 || usable == null || usable[cornerIndex[i]])
                    && test.admits(points.get(i));
        }
        if (n > 1 && (!passable[0] || !passable[n - 1])) {
            return null;
        }
        for (int i = 0; i < n; i++) {
            int ci = cornerIndex[i];
            for (int j = 0; j < n; j++) {
                int cj = cornerIndex[j];
                boolean bothCorners = ci >= 0 && cj >= 0;
                length[i * n + j] = bothCorners && testedAhead ? corners.lengthMm(ci, cj)
                        : workspace.distance(points.get(i), points.get(j));
                if (i == j) {
                    continue;
                }
                if (!passable[i] || !passable[j]) {
                    known[i * n + j] = FORBIDDEN;
                } else if (bothCorners && testedAhead) {
                    known[i * n + j] = corners.clear(ci, cj) ? ALLOWED : FORBIDDEN;
                }
            }
        }
        for (int search = 0; search < maxSearches; search++) {
            int[] previous = shortestCandidate(n, known, length);
            if (previous == null) {
                return null;
            }
            List<Integer> path = new ArrayList<>();
            for (int at = n - 1; at >= 0; at = previous[at]) {
                path.add(at);
            }
            Collections.reverse(path);
            boolean allAllowed = true;
            for (int k = 0; k + 1 < path.size(); k++) {
                int edge = path.get(k) * n + path.get(k + 1);
                if (known[edge] == UNKNOWN) {
                    boolean allowed = test.allows(points.get(path.get(k)), points.get(path.get(k + 1)));
                    known[edge] = allowed ? ALLOWED : FORBIDDEN;
                    known[path.get(k + 1) * n + path.get(k)] = known[edge];
                }
                allAllowed &= known[edge] == ALLOWED;
            }
            if (allAllowed) {
                List<ItemPosition> result = new ArrayList<>();
                for (int index : path) {
                    result.add(points.get(index));
                }
                return result;
            }
        }
        return null;
    }

    /**
     * Dense A* from point 0 to point n-1 over the segments not forbidden, each point's estimate
     * its way so far plus its straight distance to n-1 (from {@code length}): never more than any
     * way on, all of them polylines. Each point's predecessor, or null if n-1 is cut off.
     */
    private static int[] shortestCandidate(int n, byte[] known, double[] length) {
        double[] distance = new double[n];
        double[] estimate = new double[n];
        int[] previous = new int[n];
        boolean[] settled = new boolean[n];
        Arrays.fill(distance, Double.POSITIVE_INFINITY);
        Arrays.fill(estimate, Double.POSITIVE_INFINITY);
        Arrays.fill(previous, -1);
        int last = n - 1;
        distance[0] = 0;
        estimate[0] = length[last];
        for (int round = 0; round < n; round++) {
            int u = -1;
            for (int i = 0; i < n; i++) {
                if (!settled[i] && (u < 0 || estimate[i] < estimate[u])) {
                    u = i;
                }
            }
            if (u < 0 || estimate[u] == Double.POSITIVE_INFINITY) {
                return null;
            }
            if (u == last) {
                return previous;
            }
            settled[u] = true;
            for (int v = 0; v < n; v++) {
                if (!settled[v] && known[u * n + v] != FORBIDDEN && distance[u] + length[u * n + v] < distance[v]) {
                    distance[v] = distance[u] + length[u * n + v];
                    estimate[v] = distance[v] + length[v * n + last];
                    previous[v] = u;
                }
            }
        }
        return null;
    }
}
