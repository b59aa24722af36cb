package org.starl.cli;

import java.util.concurrent.atomic.AtomicReference;
import org.starl.sim.engine.Simulation;
import org.starl.sim.scenario.Scenario;
import org.starl.sim.view.LiveRun;

/**
 * {@code starl sim --gui}: the live view. Kept apart from {@link SimCommand} so that a headless
 * run never loads the viewer's classes (nor, through them, Swing).
 */
final class GuiRun {
    private final LiveRun live;

    private GuiRun(LiveRun live) {
        this.live = live;
    }

    /** Opens the window; the run is paced at {@code speed} (default real time). */
    static GuiRun open(Scenario scenario, Double speed) {
        LiveRun live = new LiveRun(scenario, speed != null ? speed : 1.0);
        live.open();
        return new GuiRun(live);
    }

    /** The view first (it paces and pauses the run), then {@code next}. */
    Simulation.Observer observer(Simulation.Observer next) {
        return simulation -> {
            live.afterSlice(simulation);
            next.afterSlice(simulation);
        };
    }

    /**
     * Runs {@code simulation} on a worker thread, so that the Swing thread stays free to draw,
     * and waits for it; the window then shows how the run ended.
     */
    Simulation.Result run(Simulation simulation) throws InterruptedException {
        AtomicReference<Simulation.Result> result = new AtomicReference<>();
        AtomicReference<RuntimeException> failure = new AtomicReference<>();
        Thread worker = new Thread(() -> {
            try {
                result.set(simulation.run());
            } catch (RuntimeException e) {
                failure.set(e);
            }
        }, "starl-sim-run");
        worker.start();
        worker.join();
        if (failure.get() != null) {
            throw failure.get();
        }
        live.finished(result.get());
        return result.get();
    }

    /** Waits until the user closes the window. */
    void awaitClosed() throws InterruptedException {
        live.awaitClosed();
    }
}
