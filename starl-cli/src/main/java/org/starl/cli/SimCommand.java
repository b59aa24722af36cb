package org.starl.cli;

import java.io.BufferedWriter;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.EnumSet;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import java.util.concurrent.Callable;
import org.starl.runtime.time.WallClock;
import org.starl.runtime.trace.TraceWriter;
import org.starl.sim.apps.AppException;
import org.starl.sim.apps.AppLoader;
import org.starl.sim.apps.StarlSources;
import org.starl.sim.check.SemanticsChecker;
import org.starl.sim.check.Trace;
import org.starl.sim.check.Violation;
import org.starl.sim.engine.Simulation;
import org.starl.sim.engine.UnknownVariableException;
import org.starl.sim.scenario.Scenario;
import org.starl.sim.scenario.ScenarioException;
import org.starl.sim.scenario.ScenarioLimits;
import org.starl.sim.scenario.ScenarioLoader;
import org.starl.sim.text.Counted;
import org.starl.sim.trace.RecordedRun;
import org.starl.sim.trace.TraceFormatException;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine;

/**
 * {@code starl sim SCENARIO.json}: runs a simulation headless, with progress and a summary;
 * with {@code --gui} in the live view; with {@code --plot} it writes the figures at the end.
 */
@Command(name = "sim", mixinStandardHelpOptions = true,
        description = {"Run a simulation of a scenario (docs/simulator.md).",
            "Real compiled programs on simulated robots. Progress on stderr, then a summary on stdout."},
        footerHeading = "%nExamples:%n",
        footer = {"  starl sim examples/wall-tour.json --trace out/tour.jsonl",
            "  starl sim examples/swap-creates.json --until 30 --plot out/swap-plots --log",
            "  starl sim examples/wall-tour.json --trace out/tour.jsonl --record loc,leg",
            "  starl sim examples/waypoint-race.json --fail-on errors,violations --json"},
        exitCodeListHeading = "%nExit codes:%n",
        exitCodeList = {"0:the run finished (whatever the programs did, unless --fail-on)",
            "1:--fail-on: a program stopped on a run-time error, or the run's trace violates D1-A1",
            "64:a bad option",
            "65:a bad scenario or program (the message names the file, line, column and key)",
            "66:the scenario does not exist or cannot be read",
            "70:internal error (a bug of StarL)",
            "73:the trace or the figures cannot be written",
            "130:interrupted by Ctrl-C, after the whole summary and a complete trace"})
final class SimCommand implements Callable<Integer> {
    /** More threads than this only cost memory: a run's robots are split among them window by window. */
    static final int MAX_THREADS = 256;
    /**
     * By default a run has no more threads than one per this many robots: a window of a few
     * robots is over before another thread could wake up to help (the way-point race of 16
     * Creates ran at 246× real time on one thread and 153× on two, 2-core machine, 2026-12-17).
     * Up to that, the run chooses as it goes between one thread and that many (Simulation#useThreadsAsFast).
     */
    static final int ROBOTS_PER_THREAD = 32;

    @Parameters(paramLabel = "SCENARIO.json", description = "the scenario to run")
    private Path scenarioFile;

    @Option(names = "--seed", paramLabel = "N", description = "the run's seed (default: the scenario's)")
    private Long seed;

    @Option(names = "--until", paramLabel = "S", description = "stop after S seconds of virtual time (default: the scenario's)")
    private Double until;

    @Option(names = "--trace", paramLabel = "FILE",
            description = "write the trace (JSON Lines; docs/reference/trace.md) to FILE (missing directories are made)")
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

    @Option(names = "--json", description = "print the summary as one JSON object")
    private boolean json;

    @Option(names = "--log", description = "echo the programs' log lines on stderr as they happen, with robot and time")
    private boolean log;

    @Option(names = "--fail-on", paramLabel = "WHAT", split = ",",
            description = "exit 1 if: 'errors', a program stopped on a run-time error; 'violations', the checker "
                    + "finds a D1-A1 violation on the run's trace (both: errors,violations)")
    private Set<FailOn> failOn = EnumSet.noneOf(FailOn.class);

    @Option(names = "--record", paramLabel = "NAME", split = ",",
            description = "record these program variables in the trace (var events: at 0 s, then at each change), "
                    + "besides the scenario's record")
    private List<String> record = List.of();

    @Option(names = "--threads", paramLabel = "N",
            description = "run the robots on N threads (default: one thread, or one per core, at most one per "
                    + ROBOTS_PER_THREAD + " robots, whichever the run finds faster as it goes); the run and its trace "
                    + "are the same for every N")
    private Integer threads;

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
        if (threads != null && (threads < 1 || threads > MAX_THREADS)) {
            err.println("starl sim: --threads must be between 1 and " + MAX_THREADS + ", not " + threads);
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
        MissingInputFile.check(scenarioFile);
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
        // The figures and the check are made from a trace: a temporary one when none was asked for.
        boolean needsTrace = plot != null || failOn.contains(FailOn.violations);
        Path traceFile = trace != null ? CannotCreateOutput.parentsOf(trace)
                : needsTrace ? Files.createTempFile("starl-sim-", ".jsonl") : null;
        try {
            GuiRun view = gui ? GuiRun.open(scenario, speed) : null;
            Simulation.Result result;
            SimSummary summary;
            try (TraceWriter writer = traceFile == null ? null : new TraceWriter(newWriter(traceFile))) {
                Simulation simulation;
                try {
                    progress.phase("starting " + Counted.of(scenario.robots().size(), "robot"));
                    // With the view, the view paces the run (its speed control starts at --speed).
                    simulation = new Simulation(scenario, apps.loaded(), runSeed, runUntil, writer,
                            view == null ? progress : view.observer(progress));
                } catch (UnknownVariableException e) {
                    progress.close();
                    err.println(scenarioFile + ": record: " + e.getMessage());
                    return StarlCommand.EXIT_BAD_INPUT;
                } catch (RuntimeException e) {
                    progress.close();
                    err.println(scenarioFile + ": the run cannot start: " + e.getMessage());
                    return StarlCommand.EXIT_BAD_INPUT;
                }
                if (threads != null) {
                    simulation.useThreads(threads);
                } else {
                    simulation.useThreadsAsFast(Math.min(Runtime.getRuntime().availableProcessors(),
                            Math.max(1, scenario.robots().size() / ROBOTS_PER_THREAD)));
                }
                try {
                    simulation.record(record);
                } catch (UnknownVariableException e) {
                    progress.close();
                    err.println("starl sim: --record " + String.join(",", record) + ": " + e.getMessage());
                    return StarlCommand.EXIT_USAGE;
                }
                if (!record.isEmpty() && writer == null) {
                    progress.message("starl sim: warning: --record without --trace or --plot: the values are kept nowhere");
                }
                if (log) {
                    simulation.onLog((robot, tS, text) -> progress.message(String.format(Locale.ROOT,
                            "log %10.3f s  robot %d: %s", tS, robot, text)));
                }
                // Ctrl-C stops the run at its next slice; the JVM waits until the summary is out.
                try (CtrlC ctrlC = CtrlC.onSignal(simulation::interrupt, "starl-sim-interrupt")) {
                    progress.running(runUntil, gui ? null : speed, scenario.robots().size());
                    result = view == null ? simulation.run() : view.run(simulation);
                    progress.close();
                    if (writer != null) {
                        writer.flush();
                    }
                    boolean interrupted = result.reason() == Simulation.EndReason.INTERRUPTED;
                    FailOn.Verdict verdict = failOn.isEmpty() || interrupted ? null
                            : FailOn.Verdict.of(failOn, result, failOn.contains(FailOn.violations)
                                    ? violations(traceFile) : null);
                    summary = new SimSummary(scenario.name(), runSeed, result, progress.elapsedSeconds(),
                            trace == null || writer == null ? -1 : writer.lines(), verdict);
                    if (json) {
                        summary.printJson(out);
                    } else {
                        summary.printText(out);
                    }
                    if (interrupted) {
                        return StarlCommand.EXIT_INTERRUPTED;
                    }
                }
            }
            if (plot != null) {
                try {
                    PlotCommand.write(RecordedRun.read(traceFile), plot, json ? err : out);
                } catch (TraceFormatException e) {
                    throw new IllegalStateException("the run's own trace cannot be read: " + e.getMessage(), e);
                }
            }
            if (view != null) {
                err.println("sim: close the window to quit");
                err.flush();
                view.awaitClosed();
            }
            return summary.verdict() != null && summary.verdict().failed() ? StarlCommand.EXIT_NEGATIVE : 0;
        } finally {
            if (trace == null && traceFile != null) {
                Files.deleteIfExists(traceFile);
            }
        }
    }

    /** The checker's verdict on the run's own trace, as {@code starl check} gives it. */
    private static List<Violation> violations(Path traceFile) {
        try {
            return new SemanticsChecker().check(Trace.read(traceFile));
        } catch (TraceFormatException e) {
            throw new IllegalStateException("the run's own trace cannot be read: " + e.getMessage(), e);
        }
    }

    private static BufferedWriter newWriter(Path file) {
        try {
            return Files.newBufferedWriter(file, StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw CannotCreateOutput.writing(file, e);
        }
    }
}
