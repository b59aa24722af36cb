package org.starl.sweep;

import java.io.BufferedWriter;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collection;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.starl.runtime.control.ControllerFactory;
import org.starl.runtime.program.ProgramFactory;
import org.starl.runtime.time.WallClock;
import org.starl.runtime.trace.TraceWriter;
import org.starl.sim.apps.AppException;
import org.starl.sim.apps.AppLoader;
import org.starl.sim.apps.StarlSources;
import org.starl.sim.check.GapReport;
import org.starl.sim.check.RobotGaps;
import org.starl.sim.check.SemanticsChecker;
import org.starl.sim.check.Trace;
import org.starl.sim.check.Violation;
import org.starl.sim.engine.RobotSummary;
import org.starl.sim.engine.Simulation;
import org.starl.sim.scenario.Scenario;
import org.starl.sim.scenario.ScenarioException;
import org.starl.sim.scenario.ScenarioLoader;
import org.starl.sim.trace.TraceFormatException;

/**
 * Runs one run of a sweep (or of a falsifier's search, {@link #forPrograms}) in this JVM and
 * measures it: exactly the run {@code starl sim} makes of the same scenario and seed (the same
 * trace, byte for byte), then what {@code starl check} says of its trace, and whether it met the
 * sweep's goal. Every program of the sweep is compiled
 * once, when the executor is made; after that {@link #run} may be called from many threads at
 * once, each run on its own.
 */
public final class RunExecutor {
    private final Sweep sweep;
    private final RowSchema schema;
    private final Map<Path, ProgramFactory> programs;
    private final ControllerFactory controllers;

    /**
     * Compiles the sweep's programs and checks that every robot of every run has the variables
     * its goal names, so that no run starts of a sweep that cannot be judged.
     *
     * @throws SweepException if a program does not compile, or a goal names a variable a robot's program lacks
     */
    public RunExecutor(Sweep sweep) throws SweepException {
        this.sweep = sweep;
        this.schema = sweep.schema();
        this.controllers = ControllerFactory.REACH_AVOID;
        AppLoader apps = new AppLoader(new StarlSources());
        // One check per set of programs and goal: the runs that share both ask the same names of the same programs.
        Map<List<Object>, RunSpec> firstByProgramSet = new LinkedHashMap<>();
        for (RunSpec spec : sweep.runs()) {
            for (Path program : spec.programs()) {
                if (!apps.loaded().containsKey(program)) {
                    try {
                        apps.load(program);
                    } catch (AppException e) {
                        throw new SweepException(sweep.file(), 0, 0, "", "scenario " + spec.scenarioNamed()
                                + ": its program does not compile: " + e.getMessage());
                    }
                }
            }
            firstByProgramSet.putIfAbsent(List.of(spec.programs(), spec.goal()), spec);
        }
        this.programs = Map.copyOf(apps.loaded());
        for (RunSpec spec : firstByProgramSet.values()) {
            checkGoalVariables(spec);
        }
    }

    private RunExecutor(Map<Path, ProgramFactory> programs, ControllerFactory controllers) {
        this.sweep = null;
        this.schema = new RowSchema(List.of());
        this.programs = Map.copyOf(programs);
        this.controllers = controllers;
    }

    /**
     * An executor of runs outside a sweep (a falsifier's): it compiles {@code programs} once and
     * gives every robot of its runs a controller made by {@code controllers}
     * ({@link ControllerFactory#REACH_AVOID}, or a deliberately broken one a test or a benchmark
     * plants). Its rows have no parameter columns, and its runs' goals are not checked against
     * the programs: give them {@link Goal#NONE}.
     *
     * @param scenarioFile the scenario whose programs these are, as a compile error names it
     * @throws SweepException if a program does not compile
     */
    public static RunExecutor forPrograms(Path scenarioFile, Collection<Path> programs, ControllerFactory controllers)
            throws SweepException {
        AppLoader apps = new AppLoader(new StarlSources());
        for (Path program : programs) {
            if (!apps.loaded().containsKey(program)) {
                try {
                    apps.load(program);
                } catch (AppException e) {
                    throw new SweepException(scenarioFile, 0, 0, "", "its program does not compile: " + e.getMessage());
                }
            }
        }
        return new RunExecutor(apps.loaded(), controllers);
    }

    /**
     * Makes the robots of {@code scenario}, with their programs and the variables its
     * {@code record} names, without running them: so that a scenario the simulation cannot start
     * from is refused before any run.
     *
     * @return null, or why the run cannot start (a recorded name no program has)
     */
    public String cannotStart(Scenario scenario, long seed) {
        try {
            new Simulation(scenario, programs, seed, scenario.untilS(), null, null, controllers);
            return null;
        } catch (RuntimeException e) {
            return e.getMessage();
        }
    }

    /**
     * Runs {@code spec}, writing its trace to {@code traceFile} (missing directories made), or to
     * a temporary file deleted afterwards if null, and measures it. The row's {@code trace}
     * column is null: whoever keeps the trace fills it.
     */
    public RunRow run(RunSpec spec, Path traceFile) {
        long startNanos = WallClock.monotonicNanos();
        Path trace = traceFile;
        try {
            if (trace == null) {
                trace = Files.createTempFile("starl-sweep-run-", ".jsonl");
            } else if (trace.toAbsolutePath().getParent() != null) {
                Files.createDirectories(trace.toAbsolutePath().getParent());
            }
            Simulated simulated = simulate(spec, trace);
            Scenario scenario = simulated.scenario();
            Simulation.Result result = simulated.result();
            Trace read = Trace.read(trace);
            List<Violation> violations = new SemanticsChecker().check(read);
            GapReport gaps = RobotGaps.measure(read);
            Map<String, Integer> byProperty = new LinkedHashMap<>();
            for (String property : Goal.PROPERTIES) {
                byProperty.put(property, 0);
            }
            for (Violation violation : violations) {
                byProperty.merge(violation.property(), 1, Integer::sum);
            }
            String ended = result.reason().traceName();
            Double allDoneS = result.reason() == Simulation.EndReason.ALL_DONE ? result.endS() : null;
            Double smallestGapMm = gaps.closest() == null ? null : gaps.closest().gapMm();
            List<String> missed = spec.goal().missed(new Goal.Outcome(ended, allDoneS, simulated.finalValues(),
                    simulated.logs(), smallestGapMm, byProperty));
            int stopped = 0;
            for (RobotSummary robot : result.robots()) {
                stopped += robot.stopReason() == null ? 0 : 1;
            }
            double wallS = (WallClock.monotonicNanos() - startNanos) / 1e9;
            return row(spec, scenario, ended, result, allDoneS, stopped, smallestGapMm, violations.size(), byProperty,
                    missed, wallS);
        } catch (IOException e) {
            throw new UncheckedIOException("run " + spec.run() + ": cannot write its trace " + trace + ": "
                    + e.getMessage(), e);
        } catch (TraceFormatException e) {
            throw new IllegalStateException("run " + spec.run() + ": its own trace cannot be read: " + e.getMessage(), e);
        } finally {
            if (traceFile == null && trace != null) {
                try {
                    Files.deleteIfExists(trace);
                } catch (IOException e) {
                    // A temporary file left behind is the system's to clean.
                }
            }
        }
    }

    /**
     * Runs {@code spec} exactly as {@link #run} does, writing its trace to {@code traceFile}, and
     * measures nothing: for a caller that measures the trace its own way (the falsifier, by its
     * robustness values), so that the trace is not read and checked twice.
     *
     * @throws IOException if the trace cannot be written
     */
    public void writeTrace(RunSpec spec, Path traceFile) throws IOException {
        simulate(spec, traceFile);
    }

    /** What a run's simulation gave, besides its trace: what its goal is judged on. */
    private record Simulated(Scenario scenario, Simulation.Result result, Map<String, List<Object>> finalValues,
                             List<List<String>> logs) {
    }

    /** Runs {@code spec}'s simulation, its trace into {@code trace}; the goal's variables and the logs kept. */
    private Simulated simulate(RunSpec spec, Path trace) throws IOException {
        Scenario scenario = scenario(spec);
        List<List<String>> logs = new ArrayList<>();
        for (int i = 0; i < scenario.robots().size(); i++) {
            logs.add(new ArrayList<>());
        }
        Map<String, List<Object>> finalValues = new LinkedHashMap<>();
        try (TraceWriter writer = new TraceWriter(newWriter(trace))) {
            Simulation simulation = new Simulation(scenario, programs, spec.seed(), scenario.untilS(), writer, null,
                    controllers);
            // As starl sim: the scenario's record, and none of the command line's.
            simulation.record(List.of());
            simulation.onLog((robot, tS, text) -> logs.get(robot).add(text));
            Simulation.Result result = simulation.run();
            for (String name : spec.goal().variables().keySet()) {
                List<Object> values = new ArrayList<>();
                for (int id = 0; id < simulation.robotCount(); id++) {
                    values.add(simulation.variable(id, name));
                }
                finalValues.put(name, values);
            }
            return new Simulated(scenario, result, finalValues, logs);
        }
    }

    private RunRow row(RunSpec spec, Scenario scenario, String ended, Simulation.Result result, Double allDoneS,
                       int stopped, Double smallestGapMm, int violations, Map<String, Integer> byProperty,
                       List<String> missed, double wallS) {
        List<Object> values = new ArrayList<>();
        values.add(spec.run());
        values.add(spec.key());
        values.add(scenario.name());
        values.add(spec.scenarioNamed());
        values.add(RunLabels.app(scenario));
        values.add(RunLabels.team(scenario));
        values.add(scenario.robots().size());
        values.add(spec.seed());
        values.addAll(spec.parameterValues());
        values.add(ended);
        values.add(result.endS());
        values.add(allDoneS);
        values.add(stopped);
        values.add(result.messagesSent());
        values.add(result.messagesLost());
        values.add(smallestGapMm);
        values.add(violations);
        for (String property : Goal.PROPERTIES) {
            values.add(byProperty.get(property));
        }
        values.add(missed.isEmpty());
        values.add(missed.isEmpty() ? null : String.join("; ", missed));
        values.add(wallS);
        values.add(null);
        return new RunRow(schema, values);
    }

    private void checkGoalVariables(RunSpec spec) throws SweepException {
        if (spec.goal().variables().isEmpty()) {
            return;
        }
        Scenario scenario = scenario(spec);
        // Made, not run: the robots and their programs exist, which is all the names need.
        Simulation simulation = new Simulation(scenario, programs, spec.seed(), scenario.untilS(), null, null);
        for (String name : spec.goal().variables().keySet()) {
            for (int id = 0; id < simulation.robotCount(); id++) {
                Set<String> names = simulation.variableNames(id);
                if (!names.contains(name)) {
                    throw SweepLoader.at(sweep.file(), goalKeyPath(spec, name), "robot " + id + " of "
                            + spec.scenarioNamed() + " runs " + scenario.robots().get(id).app().getFileName()
                            + ", which has no variable '" + name + "'; it has " + String.join(", ", names));
                }
            }
        }
    }

    /** Where the sweep file asks for the variable {@code name}: in the run's scenario entry's goal, or the sweep's. */
    private String goalKeyPath(RunSpec spec, String name) {
        int index = sweep.scenarios().indexOf(spec.scenarioFile());
        boolean own = !sweep.goal().variables().containsKey(name)
                || !spec.goal().variables().get(name).equals(sweep.goal().variables().get(name));
        return (own && index >= 0 ? "scenarios[" + index + "].goal" : "goal") + ".variables." + name;
    }

    private Scenario scenario(RunSpec spec) {
        try {
            return new ScenarioLoader().load(spec.scenarioFile(), spec.scenarioJson());
        } catch (ScenarioException e) {
            // The loader checked every run's scenario before the executor was made.
            throw new IllegalStateException("run " + spec.run() + ": " + e.getMessage(), e);
        }
    }

    private static BufferedWriter newWriter(Path file) throws IOException {
        return Files.newBufferedWriter(file, StandardCharsets.UTF_8);
    }
}
