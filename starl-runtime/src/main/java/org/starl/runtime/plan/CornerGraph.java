package org.starl.runtime.plan;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import org.starl.runtime.geom.Clearance;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.Workspace;

/**
 * The corner candidates of a map that a taut path may bend at ({@link CornerCandidates}, less
 * those outside the world or too near an obstacle), with every segment between two of them
 * tested for clearance once: a function of the map and the clearances alone, so that every
 * plan against the same map, by any robot, uses the same graph instead of finding and testing
 * it again ({@link CornerGraphs} keeps them). Immutable, and so safe to share between threads.
 *
 * <p>A map with more than {@value #TESTED_AHEAD_LIMIT} candidates keeps only the candidates:
 * testing all their pairs ahead would cost more than the few a search tests
 * ({@link LazyShortestPath}), and the table would grow with their square.
 */
final class CornerGraph {
    /** The most candidates whose segments are all tested ahead: 2,016 pairs. */
    static final int TESTED_AHEAD_LIMIT = 64;

    private final List<ItemPosition> points;
    /** Pair (i, j) at {@code i * size + j}; null if not tested ahead. */
    private final double[] lengthMm;
    private final boolean[] clear;

    private CornerGraph(List<ItemPosition> points, double[] lengthMm, boolean[] clear) {
        this.points = points;
        this.lengthMm = lengthMm;
        this.clear = clear;
    }

    /**
     * The candidates around {@code unsafe}'s corners at {@code heightsMm} that lie inside
     * {@code workspace} and keep {@code clearanceMm} from {@code unsafe}, in
     * {@link CornerCandidates}'s order; their segments tested for keeping {@code clearanceMm}
     * ({@link Clearance#segmentClear}) if there are few enough of them. The clearance a plan keeps
     * from the world's sides depends on where the robot starts and is sent, so it is not the
     * graph's: {@link #keeping} says which candidates keep it.
     */
    static CornerGraph around(Obstacles unsafe, Workspace workspace, double clearanceMm, double[] heightsMm) {
        List<ItemPosition> points = new ArrayList<>();
        for (ItemPosition candidate : CornerCandidates.around(unsafe, clearanceMm, heightsMm)) {
            if (workspace.contains(candidate) && workspace.distance(candidate, unsafe) >= clearanceMm) {
                points.add(candidate);
            }
        }
        int size = points.size();
        if (size > TESTED_AHEAD_LIMIT) {
            return new CornerGraph(Collections.unmodifiableList(points), null, null);
        }
        double[] lengthMm = new double[size * size];
        boolean[] clear = new boolean[size * size];
        for (int i = 0; i < size; i++) {
            for (int j = 0; j < size; j++) {
                lengthMm[i * size + j] = workspace.distance(points.get(i), points.get(j));
            }
            for (int j = i + 1; j < size; j++) {
                boolean segmentClear = Clearance.segmentClear(points.get(i), points.get(j), unsafe, workspace.dims(),
                        clearanceMm);
                clear[i * size + j] = segmentClear;
                clear[j * size + i] = segmentClear;
            }
        }
        return new CornerGraph(Collections.unmodifiableList(points), lengthMm, clear);
    }

    /** Which candidates keep {@code sideClearanceMm} from the sides of {@code workspace}, by index. */
    boolean[] keeping(Workspace workspace, double sideClearanceMm) {
        boolean[] keeps = new boolean[points.size()];
        for (int i = 0; i < keeps.length; i++) {
            keeps[i] = workspace.sideClearanceMm(points.get(i)) >= sideClearanceMm;
        }
        return keeps;
    }

    /** The candidates. */
    List<ItemPosition> points() {
        return points;
    }

    int size() {
        return points.size();
    }

    /** True if the segments between candidates were tested ahead: {@link #clear} and {@link #lengthMm} answer. */
    boolean testedAhead() {
        return clear != null;
    }

    /** True if the segment from candidate {@code i} to candidate {@code j} keeps the clearance; only if {@link #testedAhead}. */
    boolean clear(int i, int j) {
        return clear[i * points.size() + j];
    }

    /** The length of the segment from candidate {@code i} to candidate {@code j}; only if {@link #testedAhead}. */
    double lengthMm(int i, int j) {
        return lengthMm[i * points.size() + j];
    }
}
