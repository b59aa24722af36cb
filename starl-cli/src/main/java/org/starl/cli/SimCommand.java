package org.starl.cli;

import java.io.BufferedWriter;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashSet;
import java.util.Locale;
import java.util.Set;
import java.util.concurrent.Callable;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import org.starl.runtime.time.WallClock;
import org.starl.sim.apps.AppException;
import org.starl.sim.apps.AppLoader;
import org.starl.sim.apps.StarlSources;
import org.starl.sim.check.TraceFormatException;
import org.starl.sim.engine.ClosestRobots;
import org.starl.sim.engine.RobotSummary;
import org.starl.sim.engine.Simulation;
import org.starl.sim.scenario.Scenario;
import org.starl.sim.scenario.ScenarioException;
import org.starl.sim.scenario.ScenarioLimits;
import org.starl.sim.scenario.ScenarioLoader;
import org.starl.sim.trace.RecordedRunReader;
import org.starl.runtime.trace.TraceWriter;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code starl sim SCENARIO.json}: runs a simulation headless, with progress and a summary;
 * with {@code --gui} in the live view; with {@code --plot} it writes the figures at the end.
 */
@Command(name = "sim", mixinStandardHelpOptions = true,
        description = "Run a simulation of a scenario (docs/simulator.md): real compiled programs on simulated robots.")
final class SimCommand implements Callable<Integer> {
    @Parameters(paramLabel = "SCENARIO.json", description = "the scenario to run")
    private Path scenarioFile;

    @Option(names = "--seed", paramLabel = "N", description = "the run's seed (default: the scenario's)")
    private Long seed;

    @Option(names = "--until", paramLabel = "S", description = "stop after S seconds of virtual time (default: the scenario's)")
    private Double until;

    @Option(names = "--trace", paramLabel = "FILE", description = "write the trace (JSON Lines; docs/simulator.md, The trace format) to FILE")
    private Path trace;

    @Option(names = "--headless", description = "no window: progress and a summary on the terminal (the default)")
    private boolean headless;

    @Option(names = "--speed", paramLabel = "X",
            description = "pace the run at X times real time (default: as fast as possible; with --gui, real time)")
    private Double speed;

    @Option(names = "--gui", description = "open the live view: the world, the robots, pause, step, speed")
    private boolean gui;

    @Option(names = "--plot", paramLabel = "DIR",
            description = "at the end, write the figures (as starl plot does) into DIR")
    private Path plot;

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws Exception {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        if (speed != null && !(speed > 0)) {
            err.println("starl sim: --speed must be a positive factor, not " + speed);
            return StarlCommand.EXIT_USAGE;
        }
        if (gui && headless) {
            err.println("starl sim: --gui and --headless exclude each other");
            return StarlCommand.EXIT_USAGE;
        }
        if (gui && java.awt.GraphicsEnvironment.isHeadless()) {
            err.println("starl sim: --gui needs a display (is DISPLAY set?)");
            return StarlCommand.EXIT_USAGE;
        }
        if (!gui) {
            // Plots draw off-screen; a headless run must not need a display.
            Headless.ensure();
        }
        if (until != null && !(until > 0 && until <= ScenarioLimits.MAX_TIME_S)) {
            err.println(String.format(Locale.ROOT, "starl sim: --until must be a positive number of seconds, at most "
                    + "%,.0f, not %s", ScenarioLimits.MAX_TIME_S, until));
            return StarlCommand.EXIT_USAGE;
        }
        // The wall clock paces the run and, from its own thread, tells the progress on stderr.
        try (WallClock wall = new WallClock("starl-sim-pacer", e -> { });
             SimProgress progress = SimProgress.forSim(err, wall)) {
            Scenario scenario;
            AppLoader apps = new AppLoader(new StarlSources());
            try {
                progress.phase("loading " + scenarioFile);
                scenario = new ScenarioLoader().load(scenarioFile);
                // Each program once, however many robots run it.
                Set<Path> programs = new LinkedHashSet<>();
                for (Scenario.RobotSpec robot : scenario.robots()) {
                    programs.add(robot.app());
                }
                int k = 0;
                for (Path program : programs) {
                    progress.phase(String.format(Locale.ROOT, "compiling %s (%d of %d)", program.getFileName(), ++k,
                            programs.size()));
                    apps.load(program);
                }
            } catch (ScenarioException | AppException e) {
                progress.close();
                err.println(e.getMessage());
                return StarlCommand.EXIT_BAD_INPUT;
            }
            return run(scenario, apps, progress, out, err);
        }
    }

    private int run(Scenario scenario, AppLoader apps, SimProgress progress, PrintWriter out, PrintWriter err)
            throws Exception {
        long runSeed = seed != null ? seed : scenario.seed();
        double runUntil = until != null ? until : scenario.untilS();
        // The figures are drawn from a trace: a temporary one when none was asked for.
        Path traceFile = trace != null ? trace : plot != null ? Files.createTempFile("starl-sim-", ".jsonl") : null;
        try {
            GuiRun view = gui ? GuiRun.open(scenario, speed) : null;
            try (TraceWriter writer = traceFile == null ? null : new TraceWriter(newWriter(traceFile))) {
                Simulation simulation;
                try {
                    progress.phase(String.format(Locale.ROOT, "starting %,d robots", scenario.robots().size()));
                    // With the view, the view paces the run (its speed control starts at --speed).
                    simulation = new Simulation(scenario, apps.loaded(), runSeed, runUntil, writer,
                            view == null ? progress : view.observer(progress));
                } catch (RuntimeException e) {
                    progress.close();
                    err.println(scenarioFile + ": the run cannot start: " + e.getMessage());
                    return StarlCommand.EXIT_BAD_INPUT;
                }
                progress.running(runUntil, gui ? null : speed, scenario.robots().size());
                Simulation.Result result = runInterruptibly(simulation,
                        view == null ? simulation::run : () -> view.run(simulation));
                progress.close();
                printSummary(out, scenario, result, progress.elapsedSeconds(), trace == null ? null : writer);
            }
            if (plot != null) {
                try {
                    PlotCommand.write(new RecordedRunReader().read(traceFile), plot, out);
                } catch (TraceFormatException e) {
                    throw new IllegalStateException("the run's own trace cannot be read: " + e.getMessage(), e);
                }
            }
            if (view != null) {
                err.println("sim: close the window to quit");
                err.flush();
                view.awaitClosed();
            }
        } finally {
            if (trace == null && traceFile != null) {
                Files.deleteIfExists(traceFile);
            }
        }
        return 0;
    }

    private static BufferedWriter newWriter(Path file) throws IOException {
        Path parent = file.toAbsolutePath().getParent();
        if (parent != null) {
            Files.createDirectories(parent);
        }
        return Files.newBufferedWriter(file, StandardCharsets.UTF_8);
    }

    /**
     * Runs {@code body} (the simulation, here or on the view's worker thread); Ctrl-C ends the
     * run at the next slice with a complete trace. No viewer type appears in this signature,
     * so that picocli's reflection over this class loads none of the viewer's classes.
     */
    private static Simulation.Result runInterruptibly(Simulation simulation, Callable<Simulation.Result> body)
            throws Exception {
        CountDownLatch finished = new CountDownLatch(1);
        Thread hook = new Thread(() -> {
            simulation.interrupt();
            try {
                finished.await(10, TimeUnit.SECONDS);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }, "starl-sim-interrupt");
        Runtime.getRuntime().addShutdownHook(hook);
        try {
            return body.call();
        } finally {
            finished.countDown();
            try {
                Runtime.getRuntime().removeShutdownHook(hook);
            } catch (IllegalStateException shuttingDown) {
                // The hook is running: the JVM is exiting after Ctrl-C, which is what we waited for.
            }
        }
    }

    private static void printSummary(PrintWriter out, Scenario scenario, Simulation.Result result, double wallS,
                                     TraceWriter writer) {
        out.printf(Locale.ROOT, "%s: %.1f s of virtual time in %.1f s (%s real time), ended by %s%n", scenario.name(),
                result.endS(), wallS, speedUp(result.endS(), wallS), result.reason().traceName());
        out.printf(Locale.ROOT, "%5s  %-24s %6s %6s %6s %8s %10s%n", "robot", "platform", "calls", "done", "failed",
                "gave-up", "travelled");
        for (RobotSummary robot : result.robots()) {
            out.printf(Locale.ROOT, "%5d  %-24s %6d %6d %6d %8d %8.2f m%s%n", robot.id(), robot.platform(), robot.calls(),
                    robot.done(), robot.failed(), robot.gaveUp(), robot.travelledMm() / 1000,
                    robot.crashed() ? "  (crashed)" : robot.stopReason() != null ? "  (" + robot.stopReason() + ")" : "");
        }
        out.printf(Locale.ROOT, "radio: %d sent, %d delivered, %d lost%n", result.messagesSent(),
                result.messagesDelivered(), result.messagesLost());
        ClosestRobots closest = result.closestRobots();
        if (closest != null) {
            out.printf(Locale.ROOT, "closest robots: %d and %d, %s at %.2f s%n", closest.robot(), closest.other(),
                    closest.gapMm() < 0 ? String.format(Locale.ROOT, "overlapping by %.1f mm", closest.overlapMm())
                            : String.format(Locale.ROOT, "%.1f mm apart", closest.gapMm()),
                    closest.atS());
        }
        if (writer != null) {
            out.printf(Locale.ROOT, "trace: %d lines%n", writer.lines());
        }
        out.flush();
    }

    private static String speedUp(double simulatedS, double wallS) {
        return wallS <= 0 ? "-" : String.format(Locale.ROOT, "%.0fx", simulatedS / wallS);
    }
}
