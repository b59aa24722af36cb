package org.starl.runtime.plan;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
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

    /** A graph's inputs; the heights as a list, so that the record's equality compares them. */
    private record Key(Obstacles unsafe, Workspace workspace, double clearanceMm, List<Double> heightsMm) {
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
        List<Double> heights = new ArrayList<>(heightsMm.length);
        for (double height : heightsMm) {
            heights.add(height);
        }
        Key key = new Key(unsafe, workspace, clearanceMm, heights);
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
