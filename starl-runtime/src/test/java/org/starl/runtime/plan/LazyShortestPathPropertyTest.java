package org.starl.runtime.plan;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Workspace;
import org.starl.runtime.random.RandomSource;

class LazyShortestPathPropertyTest {
    private static final Workspace PLANE = new Workspace(ItemPosition.ORIGIN, new ItemPosition(10_000, 10_000, 0), 2);

    /**
     * Against the shortest allowed path worked out eagerly (every segment tested, Floyd-Warshall):
     * the lazy search finds a path exactly when there is one, of the same length, over allowed
     * segments only.
     */
    @Property(tries = 300)
    void theLazySearchFindsTheShortestAllowedPath(@ForAll long seed, @ForAll @IntRange(min = 2, max = 40) int n,
                                                  @ForAll @IntRange(min = 0, max = 90) int forbiddenPercent) {
        RandomSource random = RandomSource.seeded(seed);
        List<ItemPosition> points = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            points.add(ItemPosition.of(random.nextDouble(0, 10_000), random.nextDouble(0, 10_000)));
        }
        boolean[][] allowed = new boolean[n][n];
        for (int i = 0; i < n; i++) {
            for (int j = i + 1; j < n; j++) {
                allowed[i][j] = allowed[j][i] = random.nextDouble(0, 100) >= forbiddenPercent;
            }
        }
        LazyShortestPath.SegmentTest test = (a, b) -> allowed[points.indexOf(a)][points.indexOf(b)];

        List<ItemPosition> path = LazyShortestPath.find(points, PLANE, test, n * n);

        double shortest = eagerShortest(points, allowed);
        if (Double.isInfinite(shortest)) {
            assertThat(path).isNull();
            return;
        }
        assertThat(path).isNotNull();
        assertThat(path.get(0)).isEqualTo(points.get(0));
        assertThat(path.get(path.size() - 1)).isEqualTo(points.get(n - 1));
        double length = 0;
        for (int k = 0; k + 1 < path.size(); k++) {
            assertThat(test.allows(path.get(k), path.get(k + 1))).isTrue();
            length += PLANE.distance(path.get(k), path.get(k + 1));
        }
        assertThat(length).isCloseTo(shortest, within(1e-6));
    }

    /**
     * Each run of the search, taken up after segments are forbidden, returns what a new A* that
     * scans every point for the least estimate (the way the search was first written, below)
     * does over the same segments, to the point: so the lazy search gives the same paths, ties
     * of estimate going to the lowest index. Points on a coarse grid make ties of length common;
     * the segments forbidden between runs are some of the path found and some anywhere.
     */
    @Property(tries = 500)
    void eachRunReturnsWhatANewScanForTheLeastEstimateDoes(@ForAll long seed,
                                                          @ForAll @IntRange(min = 1, max = 60) int n,
                                                          @ForAll @IntRange(min = 0, max = 95) int forbiddenPercent,
                                                          @ForAll @IntRange(min = 1, max = 5) int gridCells) {
        RandomSource random = RandomSource.seeded(seed);
        List<ItemPosition> points = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            points.add(ItemPosition.of(1000.0 * random.nextInt(gridCells + 1), 1000.0 * random.nextInt(gridCells + 1)));
        }
        byte[] known = new byte[n * n];
        double[] length = new double[n * n];
        for (int i = 0; i < n; i++) {
            for (int j = 0; j < n; j++) {
                length[i * n + j] = PLANE.distance(points.get(i), points.get(j));
            }
            for (int j = i + 1; j < n; j++) {
                byte state = random.nextDouble(0, 100) < forbiddenPercent ? LazyShortestPath.FORBIDDEN
                        : LazyShortestPath.UNKNOWN;
                known[i * n + j] = state;
                known[j * n + i] = state;
            }
        }
        CandidateSearch search = new CandidateSearch(n, known, length);

        for (int round = 0; round < 30; round++) {
            int[] expected = scanForLeastEstimate(n, known, length);
            int[] previous = search.run();
            if (expected == null) {
                assertThat(previous).isNull();
                return;
            }
            assertThat(previous).containsExactly(expected);
            for (int at = n - 1; at > 0; at = previous[at]) {
                if (random.nextInt(3) == 0) {
                    search.forbid(previous[at], at);
                }
            }
            for (int extra = random.nextInt(3); extra > 0; extra--) {
                search.forbid(random.nextInt(n), random.nextInt(n));
            }
        }
    }

    /** A* that picks the next point by a scan of them all, the lowest index among equal estimates. */
    private static int[] scanForLeastEstimate(int n, byte[] known, double[] length) {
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
                if (!settled[v] && known[u * n + v] != LazyShortestPath.FORBIDDEN
                        && distance[u] + length[u * n + v] < distance[v]) {
                    distance[v] = distance[u] + length[u * n + v];
                    estimate[v] = distance[v] + length[v * n + last];
                    previous[v] = u;
                }
            }
        }
        return null;
    }

    private static double eagerShortest(List<ItemPosition> points, boolean[][] allowed) {
        int n = points.size();
        double[][] d = new double[n][n];
        for (int i = 0; i < n; i++) {
            for (int j = 0; j < n; j++) {
                d[i][j] = i == j ? 0 : allowed[i][j] ? PLANE.distance(points.get(i), points.get(j))
                        : Double.POSITIVE_INFINITY;
            }
        }
        for (int k = 0; k < n; k++) {
            for (int i = 0; i < n; i++) {
                for (int j = 0; j < n; j++) {
                    d[i][j] = Math.min(d[i][j], d[i][k] + d[k][j]);
                }
            }
        }
        return d[0][n - 1];
    }
}
