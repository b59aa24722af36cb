package org.starl.sim.view;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.Queue;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.atomic.AtomicReference;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.time.WallClock;
import org.starl.sim.engine.RobotState;
import org.starl.sim.engine.Simulation;
import org.starl.sim.scenario.Scenario;

/**
 * The live view of a run ({@code starl sim --gui}). It is the run's {@link Simulation.Observer}:
 * after each slice, on the run's thread, it records trails, applies the radio switches asked
 * for, publishes a {@link Snapshot} for the Swing thread (through an atomic reference, so the
 * Swing thread never touches the run's state), paces the run and holds it while paused. It
 * judges contact itself from the true positions ({@link LiveContacts}): the run tells contacts
 * only to its trace. The run itself must go on a thread other than Swing's.
 */
public final class LiveRun implements Simulation.Observer, RunControls {
    private static final long PUBLISH_EVERY_NANOS = 30_000_000L;
    private static final long SLICE_S_MICROS = 10_000;

    private final Scenario scenario;
    private final Object lock = new Object();
    private final AtomicReference<Snapshot> latest = new AtomicReference<>();
    private final Queue<Integer> radioToggles = new ConcurrentLinkedQueue<>();
    private final CountDownLatch closed = new CountDownLatch(1);
    private final List<Trail> trails = new ArrayList<>();
    private final LiveContacts contacts;
    private volatile boolean paused;
    private volatile double speed;
    private volatile int stepSlices;
    private volatile boolean windowClosed;
    private volatile String ending;
    private volatile Simulation simulation;
    // Written under the lock by either thread; volatile so the unlocked speed-up reading sees them.
    private volatile long anchorWallNanos = WallClock.monotonicNanos();
    private volatile double anchorSimS;
    private long lastPublishNanos;
    private double shownSpeedUp;

    /**
     * A live view of a run of {@code scenario}, paced at {@code speed} times real time
     * (infinity: as fast as it goes); the user can change it.
     */
    public LiveRun(Scenario scenario, double speed) {
        this.scenario = scenario;
        this.speed = speed;
        for (int i = 0; i < scenario.robots().size(); i++) {
            trails.add(new Trail());
        }
        this.contacts = new LiveContacts(scenario);
        latest.set(new Snapshot(scenario.name(), 0, "starting", scenario.world().min(), scenario.world().max(),
                scenario.obstacles(), scenario.waypoints(), List.of()));
    }

    /** Opens the window (on the Swing thread); returns at once. */
    public void open() {
        ViewerWindow.show("StarL sim: " + scenario.name(), this);
    }

    /** Waits until the user closes the window. */
    public void awaitClosed() throws InterruptedException {
        closed.await();
    }

    /** Shows how the run ended; the window stays open. */
    public void finished(Simulation.Result result) {
        ending = "ended by " + result.reason().traceName();
        Simulation run = simulation;
        if (run != null) {
            latest.set(snapshot(run));
        }
    }

    @Override
    public void afterSlice(Simulation run) {
        if (simulation == null) {
            // Pace from the first slice, not from when the window opened.
            synchronized (lock) {
                reanchor(0);
            }
        }
        simulation = run;
        Integer toggle;
        while ((toggle = radioToggles.poll()) != null) {
            run.setRadio(toggle, !run.robotState(toggle).radioOn());
        }
        ItemPosition[] positions = new ItemPosition[trails.size()];
        for (int i = 0; i < trails.size(); i++) {
            positions[i] = run.pose(i).position();
            trails.get(i).add(positions[i]);
        }
        // Every slice, not only when a picture is published: a touch lasts as little as one physics step.
        contacts.observe(run.nowS(), positions);
        long now = WallClock.monotonicNanos();
        if (now - lastPublishNanos >= PUBLISH_EVERY_NANOS || paused) {
            lastPublishNanos = now;
            shownSpeedUp = (run.nowS() - anchorSimS) / Math.max(1e-9, (now - anchorWallNanos) / 1e9);
            latest.set(snapshot(run));
        }
        if (windowClosed) {
            run.interrupt();
            return;
        }
        pace(run);
        holdWhilePaused(run);
    }

    private void pace(Simulation run) {
        double x = speed;
        if (Double.isInfinite(x)) {
            return;
        }
        synchronized (lock) {
            while (!windowClosed) {
                double aheadS = (run.nowS() - anchorSimS) / x - (WallClock.monotonicNanos() - anchorWallNanos) / 1e9;
                if (aheadS <= 0.001 || speed != x) {
                    break;
                }
                waitMillis((long) Math.ceil(aheadS * 1000));
            }
        }
    }

    private void holdWhilePaused(Simulation run) {
        synchronized (lock) {
            if (stepSlices > 0) {
                stepSlices--;
                if (stepSlices > 0) {
                    return;
                }
                latest.set(snapshot(run));
            }
            boolean held = false;
            while (paused && stepSlices == 0 && !windowClosed) {
                if (!held) {
                    // The pause may have come between two publications: show where the run holds.
                    latest.set(snapshot(run));
                }
                held = true;
                waitMillis(100);
            }
            if (held) {
                reanchor(run.nowS());
            }
        }
    }

    private void reanchor(double simS) {
        anchorSimS = simS;
        anchorWallNanos = WallClock.monotonicNanos();
    }

    private void waitMillis(long millis) {
        try {
            // Waiting on the lock rather than sleeping: a press of a control wakes the run at once.
            lock.wait(Math.max(1, millis));
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            windowClosed = true;
        }
    }

    /** The picture of the run now; on the run's thread. */
    Snapshot snapshot(Simulation run) {
        List<Snapshot.Robot> robots = new ArrayList<>();
        for (int i = 0; i < run.robotCount(); i++) {
            RobotState s = run.robotState(i);
            Pose pose = s.pose();
            Map<String, String> variables = new LinkedHashMap<>();
            variables.put("active / done / failed", s.flags().active() + " / " + s.flags().done() + " / "
                    + s.flags().failed());
            variables.put("target", s.target() == null ? "-" : s.target().format(0));
            s.locals().forEach((name, value) -> variables.put("local " + name, value));
            s.shared().forEach((name, value) -> variables.put("shared " + name, String.valueOf(value)));
            // A crashed robot is an obstacle that others run into; the simulator reports no contact of its own.
            String contactWith = s.crashed() ? null : contacts.contactWith(i, run.nowS());
            if (contactWith != null) {
                variables.put("contact", contactWith);
            }
            robots.add(new Snapshot.Robot(i, s.platform(), s.dims() == 3, s.radiusMm(), pose.position().x(),
                    pose.position().y(), pose.position().z(), pose.yawRad(), s.flags().active(), s.flags().done(),
                    s.flags().failed(), s.target(), s.plan(), trails.get(i).copy(), s.crashed(), s.radioOn(),
                    variables, contactWith));
        }
        return new Snapshot(scenario.name(), run.nowS(), status(), scenario.world().min(), scenario.world().max(),
                scenario.obstacles(), scenario.waypoints(), robots);
    }

    private String status() {
        if (ending != null) {
            return ending;
        }
        String pace = Double.isInfinite(speed) ? "as fast as it goes" : String.format(Locale.ROOT, "at %sx", speed);
        return paused ? "paused" : String.format(Locale.ROOT, "%.1fx real time (%s)", shownSpeedUp, pace);
    }

    @Override
    public Snapshot latest() {
        return latest.get();
    }

    @Override
    public void tick() {
        // The run's thread publishes; nothing to advance here.
    }

    @Override
    public boolean paused() {
        return paused;
    }

    @Override
    public void setPaused(boolean pause) {
        synchronized (lock) {
            paused = pause;
            lock.notifyAll();
        }
    }

    @Override
    public void step() {
        synchronized (lock) {
            paused = true;
            stepSlices = (int) Math.round(STEP_S * 1_000_000 / SLICE_S_MICROS);
            lock.notifyAll();
        }
    }

    @Override
    public void setSpeed(double newSpeed) {
        synchronized (lock) {
            speed = newSpeed;
            Simulation run = simulation;
            anchorSimS = run == null ? 0 : run.nowS();
            anchorWallNanos = WallClock.monotonicNanos();
            lock.notifyAll();
        }
    }

    @Override
    public double speed() {
        return speed;
    }

    @Override
    public Optional<RadioSwitch> radios() {
        return Optional.of(radioToggles::add);
    }

    @Override
    public Optional<Timeline> timeline() {
        return Optional.empty();
    }

    @Override
    public void closed() {
        synchronized (lock) {
            windowClosed = true;
            lock.notifyAll();
        }
        closed.countDown();
    }
}
