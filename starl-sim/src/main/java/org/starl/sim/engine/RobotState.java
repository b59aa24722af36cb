package org.starl.sim.engine;

import java.util.List;
import java.util.Map;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.vars.ControlFlags;

/**
 * A robot as a viewer sees it at one moment (see {@link Simulation#robotState}): its true pose,
 * flags, the target of its last {@code doReachAvoid} call (null before the first), the last
 * path its planner found, whether it crashed or has its radio on, and its program's local and
 * shared variables as text.
 */
public record RobotState(int id, String platform, int dims, double radiusMm, Pose pose, ControlFlags flags,
                         ItemPosition target, List<ItemPosition> plan, boolean crashed, boolean radioOn,
                         Map<String, String> locals, Map<String, Object> shared) {
}
