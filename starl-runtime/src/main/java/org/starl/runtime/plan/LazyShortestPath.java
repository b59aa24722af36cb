package org.starl.runtime.plan;

import java.util.ArrayList;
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
 * <p>Each search is an A* over all the points, guided by the straight distance to the last,
 * that takes up the search before from where that one first relaxed a segment forbidden since
 * ({@link CandidateSearch}). In a large graph (the corners round a few robots standing near a
 * plan's target: some 200 points) a search costs more than a test, so every untested segment
 * of a path is tested at once, not only up to the first that fails: on a 64-robot race run
 * into its jam, a fifth fewer searches for an eighth more tests, and A* scans less than a
 * third of the rows Dijkstra did. Both give the same paths as Dijkstra stopping at the first
 * failure: the shortest allowed one, up to ties of length.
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

    static final byte UNKNOWN = 0;
    static final byte ALLOWED = 1;
    static final byte FORBIDDEN = 2;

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
        // Lengths and what is known are the same both ways along a segment: each pair is worked out once.
        for (int i = 0; i < n; i++) {
            int ci = cornerIndex[i];
            for (int j = i + 1; j < n; j++) {
                int cj = cornerIndex[j];
                boolean bothCorners = ci >= 0 && cj >= 0;
                double lengthMm = bothCorners && testedAhead ? corners.lengthMm(ci, cj)
                        : workspace.distance(points.get(i), points.get(j));
                length[i * n + j] = lengthMm;
                length[j * n + i] = lengthMm;
                byte state = !passable[i] || !passable[j] ? FORBIDDEN
                        : bothCorners && testedAhead ? (corners.clear(ci, cj) ? ALLOWED : FORBIDDEN) : UNKNOWN;
                known[i * n + j] = state;
                known[j * n + i] = state;
            }
        }
        CandidateSearch candidates = new CandidateSearch(n, known, length);
        for (int search = 0; search < maxSearches; search++) {
            int[] previous = candidates.run();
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
                    if (test.allows(points.get(path.get(k)), points.get(path.get(k + 1)))) {
                        known[edge] = ALLOWED;
                        known[path.get(k + 1) * n + path.get(k)] = ALLOWED;
                    } else {
                        candidates.forbid(path.get(k), path.get(k + 1));
                    }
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

}
