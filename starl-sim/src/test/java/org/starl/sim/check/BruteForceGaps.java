package org.starl.sim.check;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.TreeSet;
import org.starl.runtime.geom.ItemPosition;

/**
 * The gap report computed the obvious way, to check {@link RobotGaps} against: at every moment
 * that has a fix, every robot's latest fix, every pair. O(moments × n²): for small traces only.
 */
final class BruteForceGaps {
    private BruteForceGaps() {
    }

    static GapReport measure(Trace trace) {
        List<Trace.RobotTrace> robots = trace.robots();
        int n = robots.size();
        TreeSet<Double> moments = new TreeSet<>();
        for (Trace.RobotTrace robot : robots) {
            for (Trace.Event event : robot.events()) {
                if (event instanceof Trace.Position) {
                    moments.add(event.t());
                }
            }
        }
        int[] next = new int[n];
        ItemPosition[] at = new ItemPosition[n];
        GapReport.Closest closest = null;
        Map<List<Integer>, double[]> open = new TreeMap<>(BruteForceGaps::comparePairs);
        List<GapReport.Overlap> overlaps = new ArrayList<>();
        for (double t : moments) {
            for (int r = 0; r < n; r++) {
                List<Trace.Event> events = robots.get(r).events();
                while (next[r] < events.size() && events.get(next[r]).t() <= t) {
                    if (events.get(next[r]) instanceof Trace.Position p) {
                        at[r] = p.position();
                    }
                    next[r]++;
                }
            }
            for (int a = 0; a < n; a++) {
                for (int b = a + 1; b < n; b++) {
                    if (at[a] == null || at[b] == null) {
                        continue;
                    }
                    double gap = gap(robots.get(a), at[a], robots.get(b), at[b]);
                    int ida = Math.min(robots.get(a).id(), robots.get(b).id());
                    int idb = Math.max(robots.get(a).id(), robots.get(b).id());
                    if (closest == null || gap < closest.gapMm()) {
                        closest = new GapReport.Closest(ida, idb, gap, t);
                    }
                    List<Integer> pair = List.of(ida, idb);
                    double[] episode = open.get(pair);
                    if (gap < 0 && episode == null) {
                        open.put(pair, new double[] {t, -gap, t});
                    } else if (gap < 0 && -gap > episode[1]) {
                        episode[1] = -gap;
                        episode[2] = t;
                    } else if (gap >= 0 && episode != null) {
                        overlaps.add(new GapReport.Overlap(ida, idb, episode[0], t, false, episode[1], episode[2]));
                        open.remove(pair);
                    }
                }
            }
        }
        open.forEach((pair, e) -> overlaps.add(new GapReport.Overlap(pair.get(0), pair.get(1), e[0], trace.endS(), true,
                e[1], e[2])));
        overlaps.sort((p, q) -> p.startS() != q.startS() ? Double.compare(p.startS(), q.startS())
                : p.robotA() != q.robotA() ? Integer.compare(p.robotA(), q.robotA())
                : Integer.compare(p.robotB(), q.robotB()));
        return new GapReport(closest, overlaps);
    }

    private static int comparePairs(List<Integer> p, List<Integer> q) {
        return p.get(0).equals(q.get(0)) ? Integer.compare(p.get(1), q.get(1)) : Integer.compare(p.get(0), q.get(0));
    }

    private static double gap(Trace.RobotTrace a, ItemPosition pa, Trace.RobotTrace b, ItemPosition pb) {
        boolean inSpace = a.dims() == 3 || b.dims() == 3;
        double za = a.dims() == 3 ? pa.z() : 0;
        double zb = b.dims() == 3 ? pb.z() : 0;
        double dx = pa.x() - pb.x();
        double dy = pa.y() - pb.y();
        double dz = inSpace ? za - zb : 0;
        return Math.sqrt(dx * dx + dy * dy + dz * dz) - (a.radiusMm() + b.radiusMm());
    }
}
