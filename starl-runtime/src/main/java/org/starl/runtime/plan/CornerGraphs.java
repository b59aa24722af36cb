package org.starl.runtime.plan;

import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.Map;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.Workspace;

/**
 * The corner graphs of the maps a planner has planned against, most recently used first: the
 * robots of a team replan against the same map again and again, and a graph depends on the map
 * and the clearances alone ({@link CornerGraph}). At most {@value #KEPT} are kept; one asked for
 * again after it was dropped is made again, the same. Safe to use from several threads.
 */
final class CornerGraphs {
    /** Maps and clearances remembered: a team's maps, at each of the taut path's allowances. */
    static final int KEPT = 32;

    private record Key(Obstacles unsafe, Workspace workspace, double clearanceMm, double[] heightsMm) {
        @Override
        public boolean equals(Object other) {
            return other instanceof Key key && key.unsafe.equals(unsafe) && key.workspace.equals(workspace)
                    && Double.compare(key.clearanceMm, clearanceMm) == 0 && Arrays.equals(key.heightsMm, heightsMm);
        }

        @Override
        public int hashCode() {
            return ((unsafe.hashCode() * 31 + workspace.hashCode()) * 31 + Double.hashCode(clearanceMm)) * 31
                    + Arrays.hashCode(heightsMm);
        }

        @Override
        public String toString() {
            return "Key[clearanceMm=" + clearanceMm + ", heightsMm=" + Arrays.toString(heightsMm) + "]";
        }
    }

    private final Map<Key, CornerGraph> graphs = new LinkedHashMap<>(KEPT * 2, 0.75f, true) {
        private static final long serialVersionUID = 1L;

        @Override
        protected boolean removeEldestEntry(Map.Entry<Key, CornerGraph> eldest) {
            return size() > KEPT;
        }
    };

    /** {@link CornerGraph#around} of these, made at most once while it is kept. */
    CornerGraph around(Obstacles unsafe, Workspace workspace, double clearanceMm, double[] heightsMm) {
        Key key = new Key(unsafe, workspace, clearanceMm, heightsMm.clone());
        synchronized (graphs) {
            CornerGraph known = graphs.get(key);
            if (known != null) {
                return known;
            }
        }
        // Made outside the lock: another thread making the same graph meanwhile makes an equal one.
        CornerGraph made = CornerGraph.around(unsafe, workspace, clearanceMm, heightsMm);
        synchronized (graphs) {
            graphs.putIfAbsent(key, made);
            return graphs.get(key);
        }
    }
}
