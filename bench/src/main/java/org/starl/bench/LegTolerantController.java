package org.starl.bench;

import org.starl.runtime.control.Controller;
import org.starl.runtime.control.ControllerFactory;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.time.Clock;
import org.starl.runtime.vars.ControlFlags;
import org.starl.runtime.vars.VariableHolder;

/**
 * A controller with a planted bug, for the falsifier to find: it counts a target as reached
 * once the robot is within {@value #TOLERANCE_OF_LEG} of the leg's length of it (a relative
 * tolerance, a common mistake), where the semantics ask for q_d. Short legs are then judged
 * more strictly than q_d and keep D1; only legs longer than q_d / {@value #TOLERANCE_OF_LEG}
 * set {@code done} too early, so D1 fails only for starts far enough from the target.
 *
 * <p>It drives the tracker straight at the target, with no planning and no avoidance: its
 * scenarios have no obstacles and one robot.
 */
final class LegTolerantController implements Controller, VariableHolder.Listener {
    /** The part of the leg's length within which the target counts as reached. */
    static final double TOLERANCE_OF_LEG = 0.0115;

    /** Makes one for each robot. */
    static final ControllerFactory FACTORY = LegTolerantController::new;

    private final ControllerFactory.Parts parts;
    private final VariableHolder holder;
    private final VariableHolder.ControllerPort flags;
    private ItemPosition target;
    private double reachedWithinMm;
    private boolean latched;
    private Clock.TaskHandle loop;

    private LegTolerantController(ControllerFactory.Parts parts) {
        this.parts = parts;
        this.holder = parts.holder();
        this.flags = holder.claimControllerPort();
    }

    @Override
    public void start() {
        holder.addListener(this);
        long periodMicros = parts.parameters().controlPeriodMicros();
        loop = parts.clock().schedulePeriodic(periodMicros, periodMicros, this::step);
    }

    @Override
    public void halt() {
        if (loop != null) {
            loop.cancel();
        }
        target = null;
        parts.tracker().hold();
        flags.setFlags(ControlFlags.IDLE);
    }

    @Override
    public void positionLost() {
        parts.tracker().hold();
    }

    @Override
    public void positionRegained() {
    }

    @Override
    public void reachAvoidCalled() {
        target = holder.targetPos();
        // The leg is measured at the first control step, where the robot surely has a position.
        reachedWithinMm = Double.NaN;
        latched = false;
        flags.setFlags(ControlFlags.STARTED);
    }

    private void step() {
        if (target == null || !holder.hasPosition()) {
            return;
        }
        double distanceMm = distanceMm(holder.currentPos(), target);
        if (Double.isNaN(reachedWithinMm)) {
            reachedWithinMm = TOLERANCE_OF_LEG * distanceMm;
        }
        if (!latched && distanceMm <= reachedWithinMm) {
            latched = true;
            flags.setFlags(ControlFlags.DONE);
        }
        if (latched && parts.tracker().holdsStill()) {
            parts.tracker().hold();
        } else {
            parts.tracker().step(new Pose(holder.currentPos(), holder.currentYawRad()), target,
                    parts.parameters().controlPeriodS());
        }
    }

    private double distanceMm(ItemPosition from, ItemPosition to) {
        return parts.parameters().dims() == 2 ? from.planarDistance(to) : from.distance(to);
    }
}
