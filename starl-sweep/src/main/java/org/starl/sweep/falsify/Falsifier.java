package org.starl.sweep.falsify;

import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import org.starl.runtime.control.ControllerFactory;
import org.starl.runtime.time.WallClock;
import org.starl.sim.check.RobustnessReport;
import org.starl.sim.scenario.Scenario;
import org.starl.sim.scenario.ScenarioException;
import org.starl.sim.scenario.ScenarioLoader;
import org.starl.sim.trace.TraceFormatException;
import org.starl.sweep.RunExecutor;
import org.starl.sweep.SweepException;

/**
 * Searches a box of scenario values for the run that minimises the objective, a robustness value
 * (negative: a property fails or a goal is missed), by CMA-ES or at random (docs/falsify.md).
 * Every run is exactly the run {@code starl sim} makes of the scenario with its values, made by
 * the sweep engine's {@link RunExecutor}. The result — every run's number, values and
 * robustness values, the worst run, the first counterexample — is the same for any number of
 * jobs and any timing, and the same search with the same seed gives the same result.
 */
public final class Falsifier {
    /** Told of each run as it ends, from the threads that run them. */
    @FunctionalInterface
    public interface Listener {
        /** A listener told nothing. */
        Listener SILENT = run -> { };

        /** A run ended (in any order: runs end as their threads finish them). */
        void finished(FalsifyRun run);
    }

    /**
     * What a search found.
     *
     * @param search              the search made
     * @param runs                every run, by number from 0; with {@code stopAtFirst}, those up to the first counterexample
     * @param worst               the run of the smallest objective (the lowest-numbered of equal ones); null if no run
     *                            was run (every point refused)
     * @param firstCounterexample the lowest-numbered run with a negative objective, or -1 if none
     * @param wallS               the search's wall time, s (the one value that differs between machines and jobs)
     * @param cancelled           true if the search was stopped before its budget was spent ({@link #cancel})
     */
    public record Result(Search search, List<FalsifyRun> runs, FalsifyRun worst, int firstCounterexample, double wallS,
                         boolean cancelled) {
        public Result {
            runs = List.copyOf(runs);
        }

        /** True if some run's objective is negative. */
        public boolean foundCounterexample() {
            return firstCounterexample >= 0;
        }
    }

    private final Search search;
    private final RunEvaluator evaluator;
    private volatile ParallelSearch running;
    private volatile boolean cancelled;

    /** A falsifier of {@code search} whose robots run the runtime's own controller. */
    public Falsifier(Search search) throws SearchException {
        this(search, ControllerFactory.REACH_AVOID);
    }

    /**
     * A falsifier of {@code search} whose robots' controllers {@code controllers} makes (a
     * benchmark or a test plants a deliberately broken one). Compiles the scenario's programs and
     * makes the robots of the box's centre, so that a program that does not compile or a wanted
     * variable no program has is refused before any run.
     *
     * @throws SearchException if a program does not compile, or a wanted variable is none of the programs'
     */
    public Falsifier(Search search, ControllerFactory controllers) throws SearchException {
        this.search = search;
        double[] centre = new double[search.parameters().size()];
        Arrays.fill(centre, 0.5);
        Scenario plain = load(Candidates.scenario(search.scenario(), search.parameters(), search.valuesAt(centre),
                List.of()));
        Set<Path> programs = new LinkedHashSet<>();
        for (Scenario.RobotSpec robot : plain.robots()) {
            programs.add(robot.app());
        }
        RunExecutor executor;
        try {
            executor = RunExecutor.forPrograms(search.scenarioFile(), programs, controllers);
        } catch (SweepException e) {
            throw new SearchException(e.getMessage());
        }
        String problem = executor.cannotStart(plain, plain.seed());
        if (problem != null) {
            throw new SearchException(search.scenarioFile(), 0, 0, "", "the run cannot start: " + problem);
        }
        for (String name : search.goal().wantedVariables().keySet()) {
            Scenario recording = load(Candidates.scenario(search.scenario(), search.parameters(),
                    search.valuesAt(centre), List.of(name)));
            problem = executor.cannotStart(recording, recording.seed());
            if (problem != null) {
                throw SearchLoader.at(search.file(), "want." + name, "the trace cannot record it: " + problem);
            }
        }
        this.evaluator = new RunEvaluator(search, executor, new ArrayList<>(programs));
    }

    private Scenario load(ObjectNode tree) throws SearchException {
        try {
            return new ScenarioLoader().load(search.scenarioFile(), tree.toPrettyString());
        } catch (ScenarioException e) {
            throw new SearchException(e.getMessage());
        }
    }

    /** The search this falsifier makes. */
    public Search search() {
        return search;
    }

    /**
     * Runs the search on {@code jobs} threads, telling {@code listener} of each run.
     *
     * @throws SearchException  if a run's trace cannot give the values wanted (a wanted variable is no number)
     * @throws RuntimeException if a run fails (its trace cannot be written), after the runs under way end
     */
    public Result run(int jobs, Listener listener) throws SearchException, InterruptedException {
        long startNanos = WallClock.monotonicNanos();
        Map<Integer, FalsifyRun> runs = new ConcurrentHashMap<>();
        ParallelSearch parallel = new ParallelSearch(search.method(), search.parameters().size(), search.budget(),
                search.searches(), search.seed(), search.stopAtFirst(), jobs);
        running = parallel;
        if (cancelled) {
            parallel.cancel();
        }
        int stoppedAt;
        try {
            stoppedAt = parallel.run((run, s, unit) -> {
                FalsifyRun done = evaluator.evaluate(run, s, unit);
                runs.put(run, done);
                listener.finished(done);
                return done.objective();
            });
        } catch (RunEvaluator.Unmeasurable e) {
            throw SearchLoader.at(search.file(), "want", e.getMessage());
        }
        List<FalsifyRun> ordered = new ArrayList<>(runs.values());
        ordered.sort(Comparator.comparingInt(FalsifyRun::run));
        if (stoppedAt >= 0) {
            // Runs above the first counterexample may have started before it was known: they do not count.
            ordered.removeIf(run -> run.run() > stoppedAt);
        }
        FalsifyRun worst = null;
        int first = -1;
        for (FalsifyRun run : ordered) {
            if (run.refused() != null) {
                continue;
            }
            if (worst == null || run.objective() < worst.objective()) {
                worst = run;
            }
            if (first < 0 && run.isCounterexample()) {
                first = run.run();
            }
        }
        return new Result(search, ordered, worst, first, (WallClock.monotonicNanos() - startNanos) / 1e9,
                parallel.cancelled() && !complete(ordered, stoppedAt));
    }

    /** True if {@code runs} are every run the search was to make. */
    private boolean complete(List<FalsifyRun> runs, int stoppedAt) {
        return runs.size() == (stoppedAt >= 0 ? stoppedAt + 1 : search.budget());
    }

    /**
     * Stops the search: no run starts after this; {@link #run} returns once the runs under way
     * end. For Ctrl-C; it holds for good (a later {@link #run} of this falsifier starts no run).
     */
    public void cancel() {
        cancelled = true;
        ParallelSearch parallel = running;
        if (parallel != null) {
            parallel.cancel();
        }
    }

    /**
     * Runs the scenario file {@code scenarioFile} (a run's scenario written out) exactly as the
     * search ran its runs, its trace into {@code trace}, and gives the robustness values of that
     * trace; the programs it names must be the search's.
     *
     * @throws SearchException if the scenario is refused
     * @throws IOException if the scenario cannot be read or the trace written
     */
    public RobustnessReport reproduce(Path scenarioFile, Path trace) throws SearchException, IOException {
        try {
            return evaluator.runFile(scenarioFile, trace);
        } catch (ScenarioException e) {
            throw new SearchException(e.getMessage());
        } catch (TraceFormatException e) {
            throw new IllegalStateException(scenarioFile + ": its own trace cannot be read: " + e.getMessage(), e);
        }
    }

    /** The objective of {@code report}: the minimum of the search's objective values in it. */
    public double objective(RobustnessReport report) {
        return evaluator.objective(report);
    }

    /** The scenario of {@code run}: the search's scenario with the run's values, and the wanted variables recorded. */
    public ObjectNode scenarioOf(FalsifyRun run) {
        double[] values = new double[run.values().size()];
        for (int i = 0; i < values.length; i++) {
            values[i] = run.values().get(i);
        }
        return Candidates.scenario(search.scenario(), search.parameters(), values,
                new ArrayList<>(search.goal().wantedVariables().keySet()));
    }
}
