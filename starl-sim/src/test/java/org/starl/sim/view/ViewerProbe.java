package org.starl.sim.view;

import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.Toolkit;
import java.awt.image.BufferedImage;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicReference;
import java.util.function.BooleanSupplier;
import javax.imageio.ImageIO;
import javax.swing.JRootPane;
import javax.swing.SwingUtilities;
import org.awaitility.Awaitility;
import org.awaitility.core.ConditionFactory;
import org.starl.runtime.trace.TraceWriter;
import org.starl.sim.apps.AppLoader;
import org.starl.sim.apps.StarlSources;
import org.starl.sim.engine.Simulation;
import org.starl.sim.scenario.Scenario;
import org.starl.sim.scenario.ScenarioLoader;
import org.starl.sim.trace.RecordedRun;

/**
 * Run by {@link ViewerTest} in a JVM of its own whose DISPLAY is a fresh Xvfb: opens the live
 * view on a scenario, lets it run, pauses, steps, selects a robot, switches its radio off and
 * takes screenshots; then replays the run's trace (step, slider, screenshot). Prints what it saw; exits 0 if every step behaved, 1 otherwise.
 */
public final class ViewerProbe {
    private ViewerProbe() {
    }

    public static void main(String[] args) throws Exception {
        try {
            probe(Path.of(args[0]), Path.of(args[1]));
            System.exit(0);
        } catch (Throwable e) {
            e.printStackTrace();
            System.exit(1);
        }
    }

    private static void probe(Path scenarioFile, Path out) throws Exception {
        Scenario scenario = new ScenarioLoader().load(scenarioFile);
        AppLoader apps = new AppLoader(new StarlSources());
        for (Scenario.RobotSpec robot : scenario.robots()) {
            apps.load(robot.app());
        }
        LiveRun live = new LiveRun(scenario, 5.0);
        Path traceFile = out.resolve("probe.jsonl");
        TraceWriter trace = new TraceWriter(Files.newBufferedWriter(traceFile, StandardCharsets.UTF_8));
        Simulation simulation = new Simulation(scenario, apps.loaded(), scenario.seed(), 60, trace, live);
        AtomicReference<ViewerWindow> window = new AtomicReference<>();
        SwingUtilities.invokeAndWait(() -> window.set(ViewerWindow.open("probe", live)));
        Thread worker = new Thread(simulation::run, "probe-run");
        worker.start();
        await("the run reaches 2 s").until(() -> live.latest().tS() >= 2.0);

        SwingUtilities.invokeAndWait(() -> window.get().pause.doClick());
        // The run publishes "paused" from its own thread, where it holds: from then on its clock stands.
        await("the run holds").until(() -> live.latest().status().equals("paused"));
        double pausedAt = live.latest().tS();
        await("the clock stands while paused").during(Duration.ofMillis(600)).atMost(Duration.ofSeconds(3))
                .until(() -> live.latest().tS() == pausedAt);
        check(live.latest().tS() == pausedAt, "paused at " + pausedAt + " but the clock moved to " + live.latest().tS());
        System.out.println("paused at " + pausedAt);

        SwingUtilities.invokeAndWait(() -> window.get().step.doClick());
        await("a step advances the clock").until(() -> live.latest().tS() > pausedAt + 0.05);
        double stepped = awaitStill(live);
        check(Math.abs(stepped - pausedAt - RunControls.STEP_S) < 0.011, "a step went from " + pausedAt + " to " + stepped);
        check(live.paused(), "still paused after the step");
        System.out.println("stepped to " + stepped);

        SwingUtilities.invokeAndWait(() -> {
            window.get().world.select(0);
            window.get().radio.doClick();
            window.get().step.doClick();
        });
        await("robot 0's radio goes off").until(() -> !live.latest().robots().get(0).radioOn());
        SwingUtilities.invokeAndWait(() -> window.get().refresh());
        String variables = window.get().variables.getText();
        check(variables.contains("robot 0") && variables.contains("radio off"), "the variables panel: " + variables);
        System.out.println("variables:\n" + variables);

        SwingUtilities.invokeAndWait(() -> window.get().pause.doClick());
        await("the run goes on after Run").until(() -> live.latest().tS() > stepped + 0.5);
        SwingUtilities.invokeAndWait(() -> window.get().pause.doClick());
        await("the run holds again").until(() -> live.latest().status().equals("paused"));

        AtomicReference<Rectangle> bounds = new AtomicReference<>();
        SwingUtilities.invokeAndWait(() -> {
            window.get().refresh();
            // Painted now, not when the repaint manager gets to it, and flushed to the X server before the capture.
            JRootPane root = window.get().frame.getRootPane();
            root.paintImmediately(0, 0, root.getWidth(), root.getHeight());
            Toolkit.getDefaultToolkit().sync();
            bounds.set(window.get().frame.getBounds());
        });
        BufferedImage screen = new Robot().createScreenCapture(bounds.get());
        ImageIO.write(screen, "png", out.resolve("window.png").toFile());
        AtomicReference<BufferedImage> painted = new AtomicReference<>();
        SwingUtilities.invokeAndWait(() -> {
            WorldView view = window.get().world;
            BufferedImage image = new BufferedImage(view.getWidth(), view.getHeight(), BufferedImage.TYPE_INT_RGB);
            java.awt.Graphics2D g = image.createGraphics();
            view.paint(g);
            g.dispose();
            painted.set(image);
        });
        ImageIO.write(painted.get(), "png", out.resolve("world.png").toFile());
        SwingUtilities.invokeAndWait(() -> window.get().frame.dispose());
        worker.join(20_000);
        check(!worker.isAlive(), "closing the window ends the run");
        trace.close();
        replay(RecordedRun.read(traceFile), out);
        Files.writeString(out.resolve("ok"), "ok");
    }

    /** The replay of the run just seen: step, the slider, a screenshot. */
    private static void replay(RecordedRun run, Path out) throws Exception {
        CountDownLatch closed = new CountDownLatch(1);
        ReplayRun replay = new ReplayRun(run, closed::countDown);
        AtomicReference<ViewerWindow> window = new AtomicReference<>();
        SwingUtilities.invokeAndWait(() -> {
            window.set(ViewerWindow.open("replay probe", replay));
            window.get().pause.doClick();
            window.get().step.doClick();
            window.get().step.doClick();
        });
        check(Math.abs(replay.latest().tS() - 2 * RunControls.STEP_S) < 1e-9, "two steps: " + replay.latest().tS());
        SwingUtilities.invokeAndWait(() -> window.get().slider.setValue(500));
        check(Math.abs(replay.latest().tS() - run.endS() / 2) < run.endS() / 100, "the slider: " + replay.latest().tS());
        System.out.println("replay at " + replay.latest().tS() + " of " + run.endS());
        await("the replay's world view laid out").until(() -> onSwing(() -> window.get().world.getWidth() > 0
                && window.get().world.getHeight() > 0));
        AtomicReference<BufferedImage> painted = new AtomicReference<>();
        SwingUtilities.invokeAndWait(() -> {
            WorldView view = window.get().world;
            BufferedImage image = new BufferedImage(view.getWidth(), view.getHeight(), BufferedImage.TYPE_INT_RGB);
            java.awt.Graphics2D g = image.createGraphics();
            view.paint(g);
            g.dispose();
            painted.set(image);
            window.get().frame.dispose();
        });
        ImageIO.write(painted.get(), "png", out.resolve("replay.png").toFile());
        check(closed.await(5, TimeUnit.SECONDS), "closing the replay window is seen");
    }

    /** Waits (15 s at most) for what the probe names. */
    private static ConditionFactory await(String what) {
        return Awaitility.await(what).atMost(Duration.ofSeconds(15)).pollInterval(Duration.ofMillis(50));
    }

    /** The run's clock once it stands: the same on two looks 200 ms apart (a step has ended and the run holds). */
    private static double awaitStill(LiveRun live) {
        double[] last = {Double.NaN};
        return await("the step ends").pollInterval(Duration.ofMillis(200)).until(() -> {
            double now = live.latest().tS();
            boolean still = now == last[0];
            last[0] = now;
            return still ? now : Double.NaN;
        }, t -> !Double.isNaN(t));
    }

    /** {@code condition} evaluated on the Swing thread, which owns the components. */
    private static boolean onSwing(BooleanSupplier condition) throws Exception {
        AtomicBoolean result = new AtomicBoolean();
        SwingUtilities.invokeAndWait(() -> result.set(condition.getAsBoolean()));
        return result.get();
    }

    private static void check(boolean condition, String message) {
        if (!condition) {
            throw new AssertionError(message);
        }
    }
}
