package org.starl.runtime.plan;

import java.util.HashMap;
import java.util.Map;
import org.starl.runtime.geom.Clearance;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.geom.Workspace;
import org.starl.runtime.platform.Disturbance;
import org.starl.runtime.platform.Platform;
import org.starl.runtime.platform.PlantModel;
import org.starl.runtime.platform.PlatformParameters;
import org.starl.runtime.platform.WaypointTracker;
import org.starl.runtime.random.RandomSource;

/**
 * Simulates a platform's own tracker on its own plant model from one state towards one
 * point, checking the swept path as it goes: the planner's test of an edge (SEMANTICS §3).
 *
 * <p>One rollout per search remembers what it simulated: a search asks for the same
 * simulation several times (the target straight from the start; then the check that the taut
 * path is followed safely; then the shortcut of that path, which starts with the same leg), and
 * a simulation is a function of the state it starts from, the goal and the tolerance.
 */
final class Rollout {
    /** Planner rollouts model no process noise: the draws of this source are never used by noise-free models. */
    private static final RandomSource NO_NOISE = RandomSource.seeded(0);

    private final Platform platform;
    private final PlatformParameters parameters;
    private final Workspace workspace;
    private final Obstacles unsafe;
    private final double requiredClearanceMm;
    private final double sideClearanceMm;
    private final PlannerSettings settings;

    /** The end of a successful rollout: where the robot is and in what state, and how far it went. */
    record End(PlantModel state, double lengthMm) {
        ItemPosition position() {
            return state.pose().position();
        }
    }

    /** Relative allowance for rounding in a distance bounded rather than measured. */
    private static final double BOUND_ALLOWANCE = 1e-9;

    /** What a simulation that fails is remembered as. */
    private static final End FAILED = new End(null, Double.NaN);

    /** The simulations made so far, by start state (the same object), goal and tolerance. */
    private final Map<Key, End> made = new HashMap<>();

    /** A simulation asked for: from one state object (not an equal one) towards a goal. */
    private static final class Key {
        private final PlantModel from;
        private final ItemPosition goal;
        private final double toleranceMm;

        Key(PlantModel from, ItemPosition goal, double toleranceMm) {
            this.from = from;
            this.goal = goal;
            this.toleranceMm = toleranceMm;
        }

        @Override
        public boolean equals(Object other) {
            return other instanceof Key key && key.from == from && key.goal.equals(goal)
                    && Double.compare(key.toleranceMm, toleranceMm) == 0;
        }

        @Override
        public int hashCode() {
            return (System.identityHashCode(from) * 31 + goal.hashCode()) * 31 + Double.hashCode(toleranceMm);
        }
    }

    Rollout(Platform platform, PlatformParameters parameters, Workspace workspace, Obstacles unsafe,
            double requiredClearanceMm, double sideClearanceMm, PlannerSettings settings) {
        this.platform = platform;
        this.parameters = parameters;
        this.workspace = workspace;
        this.unsafe = unsafe;
        this.requiredClearanceMm = requiredClearanceMm;
        this.sideClearanceMm = sideClearanceMm;
        this.settings = settings;
    }

    /**
     * Drives a copy of {@code from} towards {@code goal} until within {@code toleranceMm} of it.
     * Returns null if the path leaves the workspace, comes too close to its sides or to the unsafe set, or
     * does not arrive within the time allowed. The state of the end returned must not be
     * changed: the same end answers the same question again.
     */
    End run(PlantModel from, ItemPosition goal, double toleranceMm) {
        Key key = new Key(from, goal, toleranceMm);
        End known = made.get(key);
        if (known == null) {
            End end = simulate(from, goal, toleranceMm);
            known = end == null ? FAILED : end;
            made.put(key, known);
        }
        return known == FAILED ? null : known;
    }

    private End simulate(PlantModel from, ItemPosition goal, double toleranceMm) {
        PlantModel plant = from.copy();
        WaypointTracker tracker = platform.newTracker(parameters, plant.actuators());
        double dtS = parameters.controlPeriodS();
        int dims = workspace.dims();
        Pose pose = plant.pose();
        ItemPosition previous = pose.position();
        // Each step's end is the next step's start: its distance from the unsafe set is measured once.
        // And a distance changes by no more than the robot moves (Obstacle#distanceMm), so far from the
        // obstacles it is not measured at all: the distance last measured, less the way come since, bounds it.
        boolean anyObstacle = !unsafe.isEmpty();
        double previousClearanceMm = anyObstacle ? unsafe.distanceMm(previous, dims) : Double.POSITIVE_INFINITY;
        boolean previousMeasured = true;
        double measuredClearanceMm = previousClearanceMm;
        double sinceMeasuredMm = 0;
        // No path inside the world is longer than its diagonal allows: a goal far outside it (a glitched
        // fix of 1e200 mm) must not buy a simulation of years.
        double straightMm = Math.min(workspace.distance(previous, goal),
                workspace.distance(workspace.min(), workspace.max()));
        double allowedS = settings.rolloutSlack() * straightMm / parameters.maxSpeedMmPerS() + settings.rolloutExtraS();
        int steps = (int) Math.ceil(allowedS / dtS);
        double lengthMm = 0;
        for (int i = 0; i < steps; i++) {
            tracker.step(pose, goal, dtS);
            plant.step(dtS, Disturbance.NONE, NO_NOISE);
            pose = plant.pose();
            ItemPosition current = pose.position();
            if (!workspace.contains(current) || workspace.sideClearanceMm(current) < sideClearanceMm) {
                return null;
            }
            double stepMm = workspace.distance(previous, current);
            if (anyObstacle) {
                sinceMeasuredMm += stepMm;
                // Rounding of the distances and of the way come is far below the allowance.
                double atLeastMm = measuredClearanceMm - sinceMeasuredMm - BOUND_ALLOWANCE * (1 + measuredClearanceMm);
                if (atLeastMm - stepMm / 2 >= requiredClearanceMm) {
                    // Both ends at least that far: Clearance would find the step clear at once.
                    previousMeasured = false;
                } else {
                    if (!previousMeasured) {
                        previousClearanceMm = unsafe.distanceMm(previous, dims);
                    }
                    double currentClearanceMm = unsafe.distanceMm(current, dims);
                    if (!Clearance.segmentClear(previous, previousClearanceMm, current, currentClearanceMm, unsafe,
                            dims, requiredClearanceMm)) {
                        return null;
                    }
                    previousClearanceMm = currentClearanceMm;
                    previousMeasured = true;
                    measuredClearanceMm = currentClearanceMm;
                    sinceMeasuredMm = 0;
                }
            }
            lengthMm += stepMm;
            if (workspace.distance(current, goal) <= toleranceMm) {
                return new End(plant, lengthMm);
            }
            previous = current;
        }
        return null;
    }
}
