package org.starl.sim.view;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.function.ToDoubleFunction;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.time.WallClock;
import org.starl.sim.trace.RecordedRun;

/**
 * A recorded run played back in the live view's window: a clock that the Swing timer moves
 * on at the chosen speed, or the slider sets; the picture at a time is made from the trace.
 */
final class ReplayRun implements RunControls {
    /** The points of all trails of a frame together, and the most and fewest of one robot. */
    private static final int TRAIL_POINTS = 200_000;
    private static final int MAX_TRAIL_POINTS = 2_000;
    private static final int MIN_TRAIL_POINTS = 50;
    private final RecordedRun run;
    private final Runnable onClosed;
    private double tS;
    private boolean paused;
    private double speed = 1;
    private long lastTickNanos = WallClock.monotonicNanos();

    ReplayRun(RecordedRun run, Runnable onClosed) {
        this.run = run;
        this.onClosed = onClosed;
    }

    @Override
    public Snapshot latest() {
        return frameAt(run, tS, paused ? "replay, paused" : String.format(Locale.ROOT, "replay at %sx", speed));
    }

    /** The picture of {@code run} at {@code t}: every robot's last recorded state then. */
    static Snapshot frameAt(RecordedRun run, double t, String status) {
        Set<Integer> crashed = new HashSet<>();
        for (RecordedRun.Fault fault : run.faults()) {
            if (fault.kind().equals("crash") && fault.t() <= t) {
                crashed.add(fault.robot());
            }
        }
        // The trails of a crowd share a budget of points, so a frame costs the same however many robots.
        int trailPoints = Math.max(MIN_TRAIL_POINTS, Math.min(MAX_TRAIL_POINTS, TRAIL_POINTS / Math.max(1,
                run.robots().size())));
        List<Snapshot.Robot> robots = new ArrayList<>();
        for (RecordedRun.Robot robot : run.robots()) {
            robots.add(robotAt(robot, t, crashed.contains(robot.id()), trailPoints));
        }
        return new Snapshot(run.scenario(), t, status, run.worldMin(), run.worldMax(), run.obstacles(), run.waypoints(),
                robots);
    }

    private static Snapshot.Robot robotAt(RecordedRun.Robot robot, double t, boolean crashed, int trailPoints) {
        int last = lastAtOrBefore(robot.poses(), t, RecordedRun.Sample::t);
        RecordedRun.Sample pose = last >= 0 ? robot.poses().get(last)
                : robot.poses().isEmpty() ? new RecordedRun.Sample(0, 0, 0, 0, 0) : robot.poses().get(0);
        List<ItemPosition> trail = new ArrayList<>();
        // At most about trailPoints points, however long the run.
        int every = Math.max(1, (last + 1) / trailPoints);
        for (int i = 0; i <= last; i += every) {
            RecordedRun.Sample p = robot.poses().get(i);
            trail.add(new ItemPosition(p.x(), p.y(), p.z()));
        }
        RecordedRun.FlagChange flags = lastOf(robot.flags(), t, RecordedRun.FlagChange::t);
        RecordedRun.Call call = lastOf(robot.calls(), t, RecordedRun.Call::t);
        RecordedRun.Plan plan = lastOf(robot.plans(), t, RecordedRun.Plan::t);
        Map<String, String> variables = new LinkedHashMap<>();
        boolean active = flags != null && flags.active();
        boolean done = flags != null && flags.done();
        boolean failed = flags != null && flags.failed();
        variables.put("active / done / failed", active + " / " + done + " / " + failed);
        variables.put("target", call == null ? "-" : call.target().format(0));
        variables.put("position", new ItemPosition(pose.x(), pose.y(), pose.z()).format(0));
        for (RecordedRun.SharedValue value : robot.shared()) {
            if (value.t() > t) {
                break;
            }
            String name = "shared " + value.name() + (value.owner() >= 0 ? "[" + value.owner() + "]" : "");
            variables.put(name, value.value());
        }
        // The recorded variables' values at t: each one's last change at or before it.
        for (RecordedRun.VariableValue value : robot.variables()) {
            if (value.t() > t) {
                break;
            }
            variables.put("var " + value.name(), value.text());
        }
        String contactWith = contactWith(robot, t);
        if (contactWith != null) {
            variables.put("contact", contactWith);
        }
        return new Snapshot.Robot(robot.id(), robot.platform(), robot.aerial(), robot.radiusMm(), pose.x(), pose.y(),
                pose.z(), pose.yaw(), active, done, failed, call == null ? null : call.target(),
                plan == null ? List.of() : plan.waypoints(), trail, crashed, true, variables, contactWith);
    }

    /**
     * What the robot touched in the {@link Snapshot#CONTACT_HOLD_S} up to {@code t}, or null. The
     * trace has a {@code contact} event only when a robot first touches something, so a robot that
     * stays pressed against a wall is marked for that long after it touched it, not while it stays.
     */
    private static String contactWith(RecordedRun.Robot robot, double t) {
        RecordedRun.Contact last = lastOf(robot.contacts(), t, RecordedRun.Contact::t);
        return last != null && t - last.t() <= Snapshot.CONTACT_HOLD_S ? last.with() : null;
    }

    /** The index of the last of {@code events} (in time order) at or before {@code t}, or -1: a binary search. */
    private static <E> int lastAtOrBefore(List<E> events, double t, ToDoubleFunction<E> time) {
        int lo = 0;
        int hi = events.size() - 1;
        int found = -1;
        while (lo <= hi) {
            int mid = (lo + hi) >>> 1;
            if (time.applyAsDouble(events.get(mid)) <= t) {
                found = mid;
                lo = mid + 1;
            } else {
                hi = mid - 1;
            }
        }
        return found;
    }

    private static <E> E lastOf(List<E> events, double t, ToDoubleFunction<E> time) {
        int last = lastAtOrBefore(events, t, time);
        return last < 0 ? null : events.get(last);
    }

    @Override
    public void tick() {
        long now = WallClock.monotonicNanos();
        double wallS = (now - lastTickNanos) / 1e9;
        lastTickNanos = now;
        if (!paused) {
            tS = Math.min(run.endS(), tS + wallS * (Double.isInfinite(speed) ? 100 : speed));
            if (tS >= run.endS()) {
                paused = true;
            }
        }
    }

    @Override
    public boolean paused() {
        return paused;
    }

    @Override
    public void setPaused(boolean pause) {
        paused = pause;
        if (!pause && tS >= run.endS()) {
            tS = 0;
        }
    }

    @Override
    public void step() {
        paused = true;
        tS = Math.min(run.endS(), tS + STEP_S);
    }

    @Override
    public void setSpeed(double newSpeed) {
        speed = newSpeed;
    }

    @Override
    public double speed() {
        return speed;
    }

    @Override
    public Optional<RadioSwitch> radios() {
        return Optional.empty();
    }

    @Override
    public Optional<Timeline> timeline() {
        return Optional.of(new Timeline() {
            @Override
            public double endS() {
                return run.endS();
            }

            @Override
            public void seek(double t) {
                tS = Math.max(0, Math.min(run.endS(), t));
            }
        });
    }

    @Override
    public void closed() {
        onClosed.run();
    }
}
