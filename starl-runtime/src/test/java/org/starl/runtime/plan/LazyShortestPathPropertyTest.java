package org.starl.runtime.plan;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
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
