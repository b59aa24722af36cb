package org.starl.runtime.plan;

import org.starl.runtime.geom.Clearance;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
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
     * does not arrive within the time allowed.
     */
    End run(PlantModel from, ItemPosition goal, double toleranceMm) {
        PlantModel plant = from.copy();
        WaypointTracker tracker = platform.newTracker(parameters, plant.actuators());
        double dtS = parameters.controlPeriodS();
        ItemPosition previous = plant.pose().position();
        // No path inside the world is longer than its diagonal allows: a goal far outside it (a glitched
        // fix of 1e200 mm) must not buy a simulation of years.
        double straightMm = Math.min(workspace.distance(previous, goal),
                workspace.distance(workspace.min(), workspace.max()));
        double allowedS = settings.rolloutSlack() * straightMm / parameters.maxSpeedMmPerS() + settings.rolloutExtraS();
        int steps = (int) Math.ceil(allowedS / dtS);
        double lengthMm = 0;
        for (int i = 0; i < steps; i++) {
            tracker.step(plant.pose(), goal, dtS);
            plant.step(dtS, Disturbance.NONE, NO_NOISE);
            ItemPosition current = plant.pose().position();
            if (!workspace.contains(current) || workspace.sideClearanceMm(current) < sideClearanceMm
                    || !Clearance.segmentClear(previous, current, unsafe, workspace.dims(), requiredClearanceMm)) {
                return null;
            }
            lengthMm += workspace.distance(previous, current);
            if (workspace.distance(current, goal) <= toleranceMm) {
                return new End(plant, lengthMm);
            }
            previous = current;
        }
        return null;
    }
}
