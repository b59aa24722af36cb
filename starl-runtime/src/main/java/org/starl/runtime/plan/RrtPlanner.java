package org.starl.runtime.plan;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.function.BooleanSupplier;
import org.starl.runtime.geom.Clearance;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.Workspace;
import org.starl.runtime.platform.PlantModel;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.util.Lists;

/**
 * The platform-independent path planner of paper §3.2 and SEMANTICS §3: a rapidly-exploring
 * random tree whose edges are simulations of the platform's own tracker on its own plant
 * model, so that a path it returns is one the robot can follow.
 *
 * <ol>
 *   <li>The target is simulated towards straight from the robot's state; if that is not
 *       safe, the taut path (below) from the start through the corner candidates alone is
 *       tried, and if it is safe it is the path, without a tree: round a map's obstacles that
 *       is the usual case, and a tree grown first and then pulled taut ends at much the same
 *       path, for many simulations more.</li>
 *   <li>Otherwise a tree starts at the robot's state. Each sample is the target (with probability
 *       {@code goalBias}) or a point drawn uniformly in the workspace.</li>
 *   <li>The nearest tree node (k-d tree) is simulated towards the sample, at most
 *       {@code maxEdgeMm} of the way; the point joins the tree, at the simulation's end state,
 *       if the swept path keeps the robot's radius plus a margin from the unsafe set and
 *       from the world's sides.
 *       Otherwise the point halfway is tried, until the gap falls under {@code minStepMm}.</li>
 *   <li>Each new node also tries the target directly; the first that reaches it ends the
 *       search. A tree of {@code maxNodes}, or {@code maxSamples} samples, gives up.</li>
 *   <li>The path is pulled taut: the shortest polyline from the robot to the target through
 *       the tree's way-points and the {@link CornerCandidates} around the obstacles' corners,
 *       over segments that keep the clearance plus an allowance for the tracker's corner
 *       cutting ({@link LazyShortestPath}), if a simulation of the tracker along it stays
 *       safe (with a larger allowance if not), less the way-points the tracker can skip.</li>
 *   <li>Failing that, the path is shortcut: along the tree's path, densified, the farthest
 *       later point that a simulation from the current point reaches safely is the next
 *       way-point.</li>
 * </ol>
 * No simulation heads for a point whose straight line from the robot's position comes closer
 * to the unsafe set than half the clearance required: the tracker heads for the point, so
 * such a simulation would run until it met the obstacle and failed. This holds for the
 * target, the tree's edges (halved, as on failure) and the shortcut's candidates (the farthest
 * whose line is open and that a simulation reaches is kept).
 *
 * <p>A robot that starts closer to an obstacle than its radius plus margin (pushed against a
 * wall) may still plan: the clearance required is then what it has at the start, so paths
 * never bring it closer. A target too close to the unsafe set for any point of its q_d-ball
 * to be safe gives up at once.
 *
 * <p>A planner may plan for several robots, side by side on several threads: what it keeps
 * between plans is only what it has worked out about the maps ({@link CornerGraphs}), which
 * does not depend on the robot, so a plan is the same whoever planned before it.
 */
public final class RrtPlanner {
    /**
     * The corner graphs of the maps planned against: every plan of this planner against the
     * same map shares its graph, so that robots sharing one planner find and test it once.
     */
    private final CornerGraphs corners = new CornerGraphs();

    /**
     * Plans {@code request} with randomness from {@code random}; {@code cancelled} is polled
     * between samples. Never throws: a search that fails (a bug, or input nobody foresaw) gives
     * the call up, with the failure as the reason, so the robot's program can retry and the
     * planning service lives on.
     */
    public PlanResult plan(PlanRequest request, RandomSource random, BooleanSupplier cancelled) {
        try {
            return new Search(request, random, cancelled, corners).run();
        } catch (RuntimeException e) {
            return new PlanResult.GaveUp("the planner failed: " + e, 0);
        }
    }

    /** Spacing of the points the shortcut may choose among. */
    private static final double SHORTCUT_SPACING_MM = 150;
    /**
     * Clearance a taut path's segments keep beyond the required one, as fractions of the
     * way-point tolerance, tried in turn: a tracker turns towards the next way-point up to the
     * tolerance before reaching one, and so cuts inside the polyline's corners.
     */
    private static final double[] TAUT_ALLOWANCES = {0.25, 0.5, 1.0};
    /**
     * The share of the required clearance that a straight line to a point must keep for a
     * simulation towards it to be run. Not all of it: the tracker's path is not the line (it turns
     * from the robot's heading first), and one that grazes the unsafe set may pass. On a
     * 256-robot race (seed 5), of the simulations whose line missed this share, 0.8 % were safe;
     * skipping them all cut the steps the planner simulated by 46 %.
     */
    private static final double OPEN_LINE_SHARE = 0.5;

    private static final class Search {
        private final PlanRequest request;
        private final RandomSource random;
        private final BooleanSupplier cancelled;
        private final Workspace workspace;
        private final PlannerSettings settings;
        private final double qdMm;
        private final double goalToleranceMm;
        private final double waypointToleranceMm;
        private final Rollout rollout;
        private final double requiredClearanceMm;
        private final double sideClearanceMm;
        private final KdTree index;
        private final CornerGraphs corners;
        private final List<PlantModel> states = new ArrayList<>();
        private final List<Integer> parents = new ArrayList<>();
        /** What each node's edge aimed at: following these way-points repeats the edges exactly. */
        private final List<ItemPosition> goals = new ArrayList<>();

        Search(PlanRequest request, RandomSource random, BooleanSupplier cancelled, CornerGraphs corners) {
            this.request = request;
            this.corners = corners;
            this.random = random;
            this.cancelled = cancelled;
            this.workspace = request.workspace().withDims(request.parameters().dims());
            this.settings = request.settings();
            this.qdMm = request.parameters().qdMm();
            this.goalToleranceMm = Math.min(request.parameters().waypointToleranceMm(), qdMm / 2);
            this.waypointToleranceMm = request.parameters().waypointToleranceMm();
            double wanted = request.parameters().radiusMm() + settings.marginMm();
            double atStart = workspace.distance(request.start().position(), request.unsafe());
            this.requiredClearanceMm = Math.min(wanted, atStart);
            // The world's sides are walls too, kept at the same distance, or at what the start or the
            // target has if less: a robot may be asked to go where a layout put it, against the side.
            double endsSide = Math.min(workspace.sideClearanceMm(request.start().position()),
                    workspace.sideClearanceMm(request.target()));
            this.sideClearanceMm = Math.max(0, Math.min(wanted, endsSide));
            this.rollout = new Rollout(request.platform(), request.parameters(), workspace, request.unsafe(),
                    requiredClearanceMm, sideClearanceMm, settings);
            this.index = new KdTree(workspace.dims(), 256);
        }

        PlanResult run() {
            ItemPosition target = request.target();
            double required = request.parameters().radiusMm() + settings.marginMm();
            double targetClearance = workspace.distance(target, request.unsafe());
            if (targetClearance + qdMm < Math.min(required, workspace.distance(request.start().position(),
                    request.unsafe()))) {
                return new PlanResult.GaveUp("the target is inside the unsafe set, or too close to it for the robot",
                        0);
            }
            PlantModel start = request.platform().newPlant(request.parameters(), request.start());
            int root = addNode(start, -1, request.start().position());
            if (workspace.distance(request.start().position(), target) <= qdMm) {
                return found(Lists.of(root), target);
            }
            int goal = tryTarget(root);
            // Round the obstacles' corners first: where a taut path from the start through the corner
            // candidates is safe (most maps, most of the time), it is the path, and no tree is grown.
            List<ItemPosition> cornered = goal >= 0 ? null : taut(Lists.of(request.start().position(), target), start);
            if (cornered != null) {
                return new PlanResult.Found(cornered, polylineLength(cornered), states.size());
            }
            for (int sample = 0; goal < 0 && sample < settings.maxSamples() && states.size() < settings.maxNodes();
                 sample++) {
                if (cancelled.getAsBoolean()) {
                    return new PlanResult.GaveUp("cancelled by a newer request", states.size());
                }
                int added = extendTowards(random.chance(settings.goalBias()) ? target : randomPoint());
                if (added >= 0) {
                    goal = tryTarget(added);
                }
            }
            if (goal < 0) {
                return new PlanResult.GaveUp("no safe path found within " + states.size() + " nodes", states.size());
            }
            return found(chainTo(goal), target);
        }

        private int addNode(PlantModel state, int parent, ItemPosition aimedAt) {
            ItemPosition p = state.pose().position();
            index.add(p.x(), p.y(), p.z());
            states.add(state);
            parents.add(parent);
            goals.add(aimedAt);
            return states.size() - 1;
        }

        private int tryTarget(int from) {
            if (!lineOpen(position(from), request.target())) {
                return -1;
            }
            Rollout.End end = rollout.run(states.get(from), request.target(), goalToleranceMm);
            return end == null ? -1 : addNode(end.state(), from, request.target());
        }

        /** Extends the tree towards {@code point}, halving on failure; returns the new node or -1. */
        private int extendTowards(ItemPosition point) {
            int near = index.nearest(point.x(), point.y(), point.z());
            ItemPosition from = position(near);
            // Short edges grow the tree by hops, leaving nodes near corners for the shortcut to use.
            double reach = Math.min(1, settings.maxEdgeMm() / Math.max(1e-9, workspace.distance(from, point)));
            ItemPosition goal = new ItemPosition(from.x() + reach * (point.x() - from.x()),
                    from.y() + reach * (point.y() - from.y()), from.z() + reach * (point.z() - from.z()));
            while (workspace.distance(from, goal) >= settings.minStepMm()) {
                Rollout.End end = lineOpen(from, goal)
                        ? rollout.run(states.get(near), goal, waypointToleranceMm) : null;
                if (end != null) {
                    return addNode(end.state(), near, goal);
                }
                goal = new ItemPosition((from.x() + goal.x()) / 2, (from.y() + goal.y()) / 2, (from.z() + goal.z()) / 2);
            }
            return -1;
        }

        private ItemPosition randomPoint() {
            ItemPosition min = workspace.min();
            ItemPosition max = workspace.max();
            double inset = request.parameters().radiusMm();
            double x = random.nextDouble(min.x() + inset, max.x() - inset);
            double y = random.nextDouble(min.y() + inset, max.y() - inset);
            double z = workspace.dims() == 2 ? request.start().position().z()
                    : random.nextDouble(min.z() + inset, Math.max(min.z() + inset, max.z() - inset));
            return new ItemPosition(x, y, z);
        }

        private ItemPosition position(int node) {
            return states.get(node).pose().position();
        }

        private List<Integer> chainTo(int node) {
            List<Integer> chain = new ArrayList<>();
            for (int n = node; n >= 0; n = parents.get(n)) {
                chain.add(n);
            }
            Collections.reverse(chain);
            return chain;
        }

        /**
         * Shortcuts the chain of tree nodes and returns the way-points, ending at the target
         * itself. The chain is first densified (a point every {@code SHORTCUT_SPACING_MM}), so
         * that the shortcut can pull the path taut around corners; from each kept point the
         * farthest later point that a simulation reaches safely is kept next. If the shortcut
         * gets stuck (a simulation from a shortcut's end state fails where the tree's edge
         * did not), the tree's own path is returned: the way-points its edges aimed at, which a
         * tracker following them one by one repeats exactly.
         */
        private PlanResult found(List<Integer> chain, ItemPosition target) {
            List<ItemPosition> treePath = new ArrayList<>();
            for (int i = 1; i < chain.size(); i++) {
                treePath.add(goals.get(chain.get(i)));
            }
            if (treePath.isEmpty()) {
                treePath.add(target);
            }
            List<ItemPosition> waypoints = treePath;
            if (chain.size() > 1) {
                PlantModel startState = states.get(chain.get(0));
                List<ItemPosition> taut = taut(treePoints(chain), startState);
                List<ItemPosition> shortcut = taut != null ? taut : shortcut(densify(chain, target), startState);
                if (shortcut != null) {
                    waypoints = shortcut;
                }
            }
            return new PlanResult.Found(waypoints, polylineLength(waypoints), states.size());
        }

        /** The robot's start, then the way-points the chain's edges aimed at (the last is the target). */
        private List<ItemPosition> treePoints(List<Integer> chain) {
            List<ItemPosition> points = new ArrayList<>();
            points.add(position(chain.get(0)));
            for (int i = 1; i < chain.size(); i++) {
                points.add(goals.get(chain.get(i)));
            }
            return points;
        }

        private List<ItemPosition> densify(List<Integer> chain, ItemPosition target) {
            List<ItemPosition> points = new ArrayList<>();
            points.add(position(chain.get(0)));
            for (int i = 1; i < chain.size(); i++) {
                ItemPosition from = points.get(points.size() - 1);
                ItemPosition to = goals.get(chain.get(i));
                int pieces = Math.max(1, (int) Math.ceil(workspace.distance(from, to) / SHORTCUT_SPACING_MM));
                for (int piece = 1; piece < pieces; piece++) {
                    double f = (double) piece / pieces;
                    points.add(new ItemPosition(from.x() + f * (to.x() - from.x()), from.y() + f * (to.y() - from.y()),
                            from.z() + f * (to.z() - from.z())));
                }
                points.add(to);
            }
            return points;
        }

        /**
         * The shortest polyline through {@code points} (the first is the start, the last the
         * target) and the corner candidates whose segments keep the clearance plus an
         * allowance, and that the tracker follows safely; null if no allowance gives one.
         */
        private List<ItemPosition> taut(List<ItemPosition> points, PlantModel startState) {
            Obstacles unsafe = request.unsafe();
            if (unsafe.isEmpty()) {
                return null;
            }
            ItemPosition start = points.get(0);
            ItemPosition target = points.get(points.size() - 1);
            double[] heights = workspace.dims() == 2 || start.z() == target.z()
                    ? new double[] {start.z()} : new double[] {start.z(), target.z()};
            for (double fraction : TAUT_ALLOWANCES) {
                double clearance = requiredClearanceMm + fraction * waypointToleranceMm;
                CornerGraph graph = corners.around(unsafe, workspace, clearance, heights);
                List<ItemPosition> nodes = new ArrayList<>();
                nodes.add(start);
                nodes.addAll(graph.points());
                nodes.addAll(points.subList(1, points.size()));
                // Corners too near the world's sides for this plan are in the list, but no path passes them.
                boolean[] usable = graph.keeping(workspace, sideClearanceMm);
                List<ItemPosition> path = LazyShortestPath.find(nodes, 1, graph, usable, workspace,
                        new ClearSegments(unsafe, workspace.dims(), clearance),
                        nodes.size() * (nodes.size() - 1) / 2 + 1);
                if (path != null && followsSafely(path.subList(1, path.size()), startState)) {
                    // Way-points closer together than the tracker's tolerance slow some trackers down; skip what it can.
                    List<ItemPosition> fewer = shortcut(path, startState);
                    return fewer != null ? fewer : new ArrayList<>(path.subList(1, path.size()));
                }
            }
            return null;
        }

        /**
         * True if the straight line from {@code from} to {@code to} keeps {@link #OPEN_LINE_SHARE}
         * of the required clearance from the unsafe set: only then is a simulation towards
         * {@code to} worth running. A line with an end outside the world is left to the simulation,
         * which fails it as soon as the robot leaves the world: only a line inside the world (no
         * longer than its diagonal) is cut in halves down to {@link Clearance#RESOLUTION_MM}.
         */
        private boolean lineOpen(ItemPosition from, ItemPosition to) {
            return !workspace.contains(from) || !workspace.contains(to)
                    || Clearance.segmentClear(from, to, request.unsafe(), workspace.dims(),
                            OPEN_LINE_SHARE * requiredClearanceMm);
        }

        /** True if the tracker, following {@code waypoints} from {@code state}, keeps clear all the way. */
        private boolean followsSafely(List<ItemPosition> waypoints, PlantModel state) {
            PlantModel at = state;
            for (int i = 0; i < waypoints.size(); i++) {
                Rollout.End end = rollout.run(at, waypoints.get(i),
                        i == waypoints.size() - 1 ? goalToleranceMm : waypointToleranceMm);
                if (end == null) {
                    return false;
                }
                at = end.state();
            }
            return true;
        }

        /** Greedy farthest-reachable shortcut over {@code points} (the first is the start); null if stuck. */
        private List<ItemPosition> shortcut(List<ItemPosition> points, PlantModel startState) {
            List<ItemPosition> waypoints = new ArrayList<>();
            PlantModel state = startState;
            int at = 0;
            int last = points.size() - 1;
            while (at < last) {
                int next = -1;
                ItemPosition here = state.pose().position();
                for (int candidate = last; candidate > at && next < 0; candidate--) {
                    if (!lineOpen(here, points.get(candidate))) {
                        continue;
                    }
                    Rollout.End end = rollout.run(state, points.get(candidate),
                            candidate == last ? goalToleranceMm : waypointToleranceMm);
                    if (end != null) {
                        next = candidate;
                        state = end.state();
                    }
                }
                if (next < 0) {
                    return null;
                }
                waypoints.add(points.get(next));
                at = next;
            }
            if (waypoints.isEmpty()) {
                waypoints.add(points.get(last));
            }
            return waypoints;
        }

        private double polylineLength(List<ItemPosition> waypoints) {
            double length = 0;
            ItemPosition previous = request.start().position();
            for (ItemPosition waypoint : waypoints) {
                length += workspace.distance(previous, waypoint);
                previous = waypoint;
            }
            return length;
        }
    }
}
