package org.starl.runtime.control;

import org.starl.runtime.avoid.NeighbourSource;
import org.starl.runtime.geom.Workspace;
import org.starl.runtime.plan.PlannerSettings;
import org.starl.runtime.plan.PlanningService;
import org.starl.runtime.platform.Platform;
import org.starl.runtime.platform.PlatformParameters;
import org.starl.runtime.platform.WaypointTracker;
import org.starl.runtime.time.Clock;
import org.starl.runtime.trace.TraceSink;
import org.starl.runtime.vars.VariableHolder;

/**
 * Makes a robot's controller. Robots use {@link #REACH_AVOID}; the seam exists so that a test
 * can put a deliberately broken controller on a real robot stack and show the trace checker
 * catches it.
 */
@FunctionalInterface
public interface ControllerFactory {

    /**
     * What a controller is built from; it claims the holder's controller port.
     *
     * @param neighbours where the robot learns of the robots around it, to keep out of their way
     */
    record Parts(int robotId, Clock clock, VariableHolder holder, Platform platform, PlatformParameters parameters,
                 Workspace workspace, WaypointTracker tracker, PlanningService planning, PlannerSettings plannerSettings,
                 TraceSink trace, NeighbourSource neighbours) {
    }

    /** The runtime's controller, which meets D1–A1; it re-plans past {@code 2 × radius + q_d} off its path. */
    ControllerFactory REACH_AVOID = parts -> new ReachAvoidController(parts.clock(), parts.holder(), parts.platform(),
            parts.parameters(), parts.workspace(), parts.tracker(), parts.planning(), parts.plannerSettings(),
            parts.trace(), 2 * parts.parameters().radiusMm() + parts.parameters().qdMm(), parts.robotId(),
            parts.neighbours());

    /** A controller for one robot. */
    Controller create(Parts parts);
}
