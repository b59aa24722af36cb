package org.starl.runtime.control;

import org.starl.runtime.avoid.NeighbourSource;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.geom.Segments;
import org.starl.runtime.geom.Workspace;
import org.starl.runtime.plan.PlanRequest;
import org.starl.runtime.plan.PlanResult;
import org.starl.runtime.plan.PlannerSettings;
import org.starl.runtime.plan.PlanningService;
import org.starl.runtime.platform.Platform;
import org.starl.runtime.platform.PlatformParameters;
import org.starl.runtime.platform.WaypointTracker;
import org.starl.runtime.time.Clock;
import org.starl.runtime.trace.TraceSink;
import org.starl.runtime.vars.ControlFlags;
import org.starl.runtime.vars.VariableHolder;

/**
 * The controller behind {@code doReachAvoid} (paper §3, SEMANTICS §2–3): it owns
 * {@code active}, {@code done} and {@code failed}, plans, and feeds way-points to the
 * platform's tracker. D1, D2, F1, F2 and A1 hold by construction:
 *
 * <ul>
 *   <li>{@code reach} and {@code crossed} depend only on {@code currentPos}, {@code targetPos}
 *       and {@code unsafePos}, so they change only when a position is recorded or a call
 *       completes. The controller re-evaluates them at exactly those moments (and at every
 *       control step), remembering since when each has held. When one has held for
 *       {@code d_t} — checked before its value changes, so a spell of exactly {@code d_t}
 *       counts — the flag {@code done} (or {@code failed}) is set and stays set until the
 *       next call: D2 and F2. It is never set otherwise: D1 and F1.</li>
 *   <li>{@code active} is true only while neither {@code done} nor {@code failed} holds, and
 *       it becomes false for good (until the next call) the moment either is set: A1.</li>
 *   <li>When the planner finds no safe path, or the robot makes no progress for its
 *       platform's stuck time ({@link ProgressWatch}: it is <em>blocked</em>, and the holder's
 *       {@code blocked} is set), {@code active} is cleared with {@code done} and
 *       {@code failed} false; the robot holds its position.</li>
 * </ul>
 * Other robots near it are avoided by {@link CollisionAvoider}, which steers the tracker by
 * velocity while one is in the way; avoidance changes the path, never how the flags are set.
 * The planner runs when a call completes, and again when the robot strays farther than
 * {@code strayMm} from the planned path. Once {@code done} or {@code failed} is set, or the
 * planner gave up, the tracker holds position; after {@code done}, a tracker that does not
 * hold still by itself ({@link WaypointTracker#holdsStill()}) is stepped on towards the
 * target, so that an aircraft does not drift off it. Runs on the robot's clock.
 *
 * <p>One concept in one class, though long: the flags' rules above hold because one class
 * sets them, at the moments it also plans and steps the tracker; avoidance and progress are
 * already apart.
 */
public final class ReachAvoidController implements Controller, VariableHolder.Listener {
    /** The reason of a call given up because the robot made no progress (the trace's {@code giveup}). */
    public static final String BLOCKED = "blocked";

    private final Clock clock;
    private final VariableHolder holder;
    private final VariableHolder.ControllerPort flagsPort;
    private final Platform platform;
    private final PlatformParameters parameters;
    private final Workspace workspace;
    private final WaypointTracker tracker;
    private final PlanningService planning;
    private final PlannerSettings plannerSettings;
    private final TraceSink trace;
    private final double strayMm;
    private final CollisionAvoider avoider;
    private final StandingRobots standing;
    private final ProgressWatch progress;

    private long handledCall;
    private PlanningService.Ticket planInProgress;
    private Route route;
    private boolean doneLatched;
    private boolean failedLatched;
    private boolean gaveUp;
    /** The last call ended blocked: the next one plans round the robots standing near ({@link StandingRobots}). */
    private boolean endedBlocked;
    /** This call's plans count the robots standing near as obstacles. */
    private boolean planRoundStanding;
    private long reachSinceMicros = -1;
    private long crossedSinceMicros = -1;
    private Clock.TaskHandle loop;
    private boolean halted;
    private boolean positionStale;
    private boolean avoiding;

    /**
     * A controller for one robot.
     *
     * @param tracker  the platform's tracker, driving the robot's actuators (plant model or driver)
     * @param strayMm  how far from the planned path the robot may drift before the path is re-planned
     */
    public ReachAvoidController(Clock clock, VariableHolder holder, Platform platform, PlatformParameters parameters,
                                Workspace workspace, WaypointTracker tracker, PlanningService planning,
                                PlannerSettings plannerSettings, TraceSink trace, double strayMm) {
        this(clock, holder, platform, parameters, workspace, tracker, planning, plannerSettings, trace, strayMm, 0,
                NeighbourSource.NONE);
    }

    /**
     * A controller for robot {@code robotId} that keeps out of the way of the robots
     * {@code neighbours} tells of.
     *
     * @param tracker  the platform's tracker, driving the robot's actuators (plant model or driver)
     * @param strayMm  how far from the planned path the robot may drift before the path is re-planned
     */
    public ReachAvoidController(Clock clock, VariableHolder holder, Platform platform, PlatformParameters parameters,
                                Workspace workspace, WaypointTracker tracker, PlanningService planning,
                                PlannerSettings plannerSettings, TraceSink trace, double strayMm, int robotId,
                                NeighbourSource neighbours) {
        this.clock = clock;
        this.holder = holder;
        this.flagsPort = holder.claimControllerPort();
        this.platform = platform;
        this.parameters = parameters;
        this.workspace = workspace.withDims(parameters.dims());
        this.tracker = tracker;
        this.planning = planning;
        this.plannerSettings = plannerSettings;
        this.trace = trace;
        this.strayMm = strayMm;
        this.avoider = new CollisionAvoider(robotId, neighbours, parameters, this.workspace);
        this.standing = new StandingRobots(neighbours, parameters.radiusMm(), parameters.avoidance().clearanceMm(),
                parameters.avoidance().referenceAheadMm(), parameters.radiusMm() + plannerSettings.marginMm(),
                this.workspace.dims());
        this.progress = new ProgressWatch(parameters.qdMm(), Clock.micros(parameters.avoidance().stuckAfterS()));
    }

    /** Starts watching the control variables and stepping the tracker every control period. */
    @Override
    public void start() {
        if (loop == null && !halted) {
            holder.addListener(this);
            loop = clock.schedulePeriodic(parameters.controlPeriodMicros(), parameters.controlPeriodMicros(), this::step);
        }
    }

    /**
     * Brings the robot to a safe stop for good (the program stopped, or the robot shuts down):
     * planning is abandoned, the tracker holds, {@code active} is cleared. Flags already set stay.
     */
    @Override
    public void halt() {
        if (halted) {
            return;
        }
        halted = true;
        if (loop != null) {
            loop.cancel();
        }
        cancelPlan();
        route = null;
        tracker.hold();
        publishFlags();
    }

    /** No fresh position: the robot holds and {@code active} is cleared until fixes return. */
    @Override
    public void positionLost() {
        if (halted || positionStale) {
            return;
        }
        positionStale = true;
        cancelPlan();
        route = null;
        tracker.hold();
        publishFlags();
    }

    /** Fixes are back: the current call, unless it is over, plans again from where the robot is. */
    @Override
    public void positionRegained() {
        if (halted || !positionStale) {
            return;
        }
        positionStale = false;
        progress.restart(clock.nowMicros());
        avoider.reset();
        if (handledCall != 0 && !doneLatched && !failedLatched && !gaveUp) {
            publishFlags();
            requestPlan();
        }
    }

    // ---- the variable holder's events ---------------------------------------------------

    @Override
    public void reachAvoidCalled() {
        if (halted) {
            return;
        }
        handledCall = holder.reachAvoidCalls();
        cancelPlan();
        route = null;
        doneLatched = false;
        failedLatched = false;
        gaveUp = false;
        planRoundStanding = endedBlocked;
        endedBlocked = false;
        long now = clock.nowMicros();
        progress.restart(now);
        avoider.reset();
        avoiding = false;
        reachSinceMicros = reach() ? now : -1;
        crossedSinceMicros = crossed() ? now : -1;
        if (positionStale) {
            // The call completed with active set; without fixes the robot cannot make progress.
            publishFlags();
            return;
        }
        requestPlan();
    }

    @Override
    public void positionRecorded() {
        if (halted || handledCall == 0) {
            return;
        }
        long now = clock.nowMicros();
        latchPersistentPredicates(now);
        // The new position starts (or ends) a spell of reach or crossed.
        boolean reachNow = reach();
        boolean crossedNow = crossed();
        if (!reachNow) {
            reachSinceMicros = -1;
        } else if (reachSinceMicros < 0) {
            reachSinceMicros = now;
        }
        if (!crossedNow) {
            crossedSinceMicros = -1;
        } else if (crossedSinceMicros < 0) {
            crossedSinceMicros = now;
        }
        latchPersistentPredicates(now);
    }

    // ---- control steps ------------------------------------------------------------------

    private void step() {
        if (handledCall == 0) {
            return;
        }
        latchPersistentPredicates(clock.nowMicros());
        if (keepsStation()) {
            // Done, but a robot that drifts while holding (an aircraft in wind) is kept at the target.
            tracker.step(new Pose(holder.currentPos(), holder.currentYawRad()), holder.targetPos(),
                    parameters.controlPeriodS());
            return;
        }
        if (route == null || doneLatched || failedLatched || positionStale) {
            return;
        }
        long now = clock.nowMicros();
        Pose pose = new Pose(holder.currentPos(), holder.currentYawRad());
        if (avoider.steer(pose, route.currentWaypoint(), holder.unsafePos(), now, progress.jammed(now))) {
            // Another robot is in the way: steer round it; the route is taken up again once it is clear.
            route.advancePast(pose.position(), parameters.waypointToleranceMm(), workspace);
            tracker.followVelocity(pose, avoider.velocityX(), avoider.velocityY(), avoider.heading(),
                    parameters.controlPeriodS());
            avoiding = true;
        } else {
            // Off the planned leg after steering round a robot, the leg's clearance from obstacles no longer holds.
            double stray = avoiding ? parameters.qdMm() : strayMm;
            avoiding = false;
            if (route.strayedFarther(pose.position(), stray, workspace)) {
                tracker.hold();
                route = null;
                requestPlan();
                return;
            }
            route.advancePast(pose.position(), parameters.waypointToleranceMm(), workspace);
            tracker.step(pose, route.currentWaypoint(), parameters.controlPeriodS());
        }
        progress.observe(now, route.remainingMm(pose.position(), workspace), avoider.yielding(), reach());
        if (progress.stuck(now)) {
            giveUpBlocked(now);
        }
    }

    /** No progress for the platform's stuck time: the call is given up, as when no path is found. */
    private void giveUpBlocked(long now) {
        trace.planGaveUp(now, BLOCKED, 0);
        cancelPlan();
        route = null;
        gaveUp = true;
        endedBlocked = true;
        flagsPort.setBlocked(true);
        tracker.hold();
        publishFlags();
    }

    private boolean keepsStation() {
        return doneLatched && !failedLatched && !positionStale && !tracker.holdsStill();
    }

    private void latchPersistentPredicates(long now) {
        long dwell = parameters.dtMicros();
        boolean changed = false;
        if (!doneLatched && reachSinceMicros >= 0 && now - reachSinceMicros >= dwell) {
            doneLatched = true;
            changed = true;
        }
        if (!failedLatched && crossedSinceMicros >= 0 && now - crossedSinceMicros >= dwell) {
            failedLatched = true;
            changed = true;
        }
        if (changed) {
            cancelPlan();
            route = null;
            tracker.hold();
            publishFlags();
        }
    }

    private void publishFlags() {
        boolean active = !halted && !doneLatched && !failedLatched && !gaveUp && !positionStale;
        flagsPort.setFlags(new ControlFlags(active, doneLatched, failedLatched));
    }

    // ---- planning -----------------------------------------------------------------------

    private void requestPlan() {
        if (!holder.hasPosition()) {
            // No fix yet: plan at the first control step that has one.
            route = null;
            clock.schedule(parameters.controlPeriodMicros(), this::retryPlanWhenPositioned);
            return;
        }
        long call = handledCall;
        Obstacles unsafe = holder.unsafePos();
        if (planRoundStanding) {
            // Only the plan counts them: the flags still answer to the program's unsafe set alone.
            unsafe = unsafe.union(standing.near(holder.currentPos(), holder.targetPos()));
        }
        PlanRequest request = new PlanRequest(platform, parameters, workspace,
                new Pose(holder.currentPos(), holder.currentYawRad()), holder.targetPos(), unsafe, plannerSettings);
        planInProgress = planning.submit(request, result -> onPlan(call, result));
    }

    private void retryPlanWhenPositioned() {
        if (!halted && route == null && planInProgress == null && !doneLatched && !failedLatched && !gaveUp) {
            requestPlan();
        }
    }

    private void onPlan(long call, PlanResult result) {
        if (halted || call != handledCall) {
            return;
        }
        planInProgress = null;
        long now = clock.nowMicros();
        if (result instanceof PlanResult.Found found) {
            trace.planFound(now, found.waypoints(), found.lengthMm(), found.nodes());
            if (!doneLatched && !failedLatched) {
                route = new Route(holder.currentPos(), found.waypoints());
                progress.newRoute();
            }
        } else if (result instanceof PlanResult.GaveUp gaveUpResult) {
            trace.planGaveUp(now, gaveUpResult.reason(), gaveUpResult.nodes());
            gaveUp = true;
            tracker.hold();
            publishFlags();
        }
    }

    private void cancelPlan() {
        if (planInProgress != null) {
            planInProgress.cancel();
            planInProgress = null;
        }
    }

    // ---- predicates ---------------------------------------------------------------------

    private boolean reach() {
        return workspace.distance(holder.currentPos(), holder.targetPos()) <= parameters.qdMm();
    }

    private boolean crossed() {
        Obstacles unsafe = holder.unsafePos();
        return !unsafe.isEmpty() && workspace.distance(holder.currentPos(), unsafe) <= parameters.qdMm();
    }

    /** The planned way-points and how far along them the robot is. */
    private static final class Route {
        private final java.util.List<ItemPosition> waypoints;
        private ItemPosition legStart;
        private int next;

        Route(ItemPosition start, java.util.List<ItemPosition> waypoints) {
            this.waypoints = waypoints;
            this.legStart = start;
        }

        ItemPosition currentWaypoint() {
            return waypoints.get(next);
        }

        /** How far the robot at {@code position} still has to go: to the current way-point, then along the rest. */
        double remainingMm(ItemPosition position, Workspace workspace) {
            double remaining = workspace.distance(position, waypoints.get(next));
            for (int i = next + 1; i < waypoints.size(); i++) {
                remaining += workspace.distance(waypoints.get(i - 1), waypoints.get(i));
            }
            return remaining;
        }

        /**
         * Moves on to the next way-point once within {@code toleranceMm} of an intermediate one,
         * at most one per step: exactly what the planner's simulations did.
         */
        void advancePast(ItemPosition position, double toleranceMm, Workspace workspace) {
            if (next < waypoints.size() - 1 && workspace.distance(position, waypoints.get(next)) <= toleranceMm) {
                legStart = waypoints.get(next);
                next++;
            }
        }

        /** True if {@code position} is farther than {@code limitMm} from the leg being followed. */
        boolean strayedFarther(ItemPosition position, double limitMm, Workspace workspace) {
            return Segments.distanceMm(position, legStart, waypoints.get(next), workspace.dims()) > limitMm;
        }
    }
}
