package org.starl.runtime.plan;

import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.geom.Workspace;
import org.starl.runtime.platform.Platform;
import org.starl.runtime.platform.PlatformParameters;

/**
 * What to plan: from the robot's pose to the target, avoiding the unsafe set, inside the
 * workspace, for a platform whose tracker and plant model the planner simulates.
 */
public record PlanRequest(Platform platform, PlatformParameters parameters, Workspace workspace, Pose start,
                          ItemPosition target, Obstacles unsafe, PlannerSettings settings) {
}
