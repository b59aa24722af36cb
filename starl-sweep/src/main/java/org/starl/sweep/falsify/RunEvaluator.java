package org.starl.sweep.falsify;

import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.starl.sim.check.Robustness;
import org.starl.sim.check.RobustnessReport;
import org.starl.sim.check.SemanticsChecker;
import org.starl.sim.scenario.Scenario;
import org.starl.sim.scenario.ScenarioException;
import org.starl.sim.scenario.ScenarioLoader;
import org.starl.sim.trace.TraceFormatException;
import org.starl.sweep.Goal;
import org.starl.sweep.RunExecutor;
import org.starl.sweep.RunSpec;

/**
 * Runs one point of a search: the scenario with the point's values, through the sweep engine's
 * {@link RunExecutor} (exactly the run {@code starl sim} makes of it), then the robustness
 * values of its trace and their minimum over the objective's names.
 */
final class RunEvaluator {
    /** The slack of the robustness values' D2 and F2, s: the checker's own. */
    static final double SLACK_S = SemanticsChecker.DEFAULT_SLACK_S;

    private final Search search;
    private final RunExecutor executor;
    private final List<Path> programs;
    private final List<String> recorded;

    RunEvaluator(Search search, RunExecutor executor, List<Path> programs) {
        this.search = search;
        this.executor = executor;
        this.programs = List.copyOf(programs);
        this.recorded = new ArrayList<>(search.goal().wantedVariables().keySet());
    }

    /** The scenario of the point {@code unit}, as JSON. */
    ObjectNode scenario(double[] unit) {
        return Candidates.scenario(search.scenario(), search.parameters(), search.valuesAt(unit), recorded);
    }

    FalsifyRun evaluate(int run, int searchIndex, double[] unit) {
        double[] values = search.valuesAt(unit);
        List<Double> valueList = new ArrayList<>();
        for (double value : values) {
            valueList.add(value);
        }
        String json = Candidates.scenario(search.scenario(), search.parameters(), values, recorded).toPrettyString();
        Scenario scenario;
        try {
            scenario = new ScenarioLoader().load(search.scenarioFile(), json);
        } catch (ScenarioException e) {
            return new FalsifyRun(run, searchIndex, valueList, Double.NaN, null,
                    (e.keyPath().isEmpty() ? "" : e.keyPath() + ": ") + e.problem());
        }
        ObjectNode key = JsonNodeFactory.instance.objectNode();
        key.put("run", run);
        for (int i = 0; i < values.length; i++) {
            key.put(search.parameters().get(i).path().text(), values[i]);
        }
        RunSpec spec = new RunSpec(run, key.toString(), search.scenarioFile().getFileName().toString(),
                search.scenarioFile(), json, scenario.seed(), List.of(), Goal.NONE, programs);
        Path trace = null;
        try {
            trace = Files.createTempFile("starl-falsify-run-", ".jsonl");
            executor.writeTrace(spec, trace);
            RobustnessReport report;
            try {
                report = Robustness.measure(trace, search.goal(), SLACK_S);
            } catch (IllegalArgumentException e) {
                // A wanted variable that is no number: every run would fail alike.
                throw new Unmeasurable(e.getMessage(), e);
            }
            return new FalsifyRun(run, searchIndex, valueList, objective(report), report, null);
        } catch (IOException e) {
            throw new UncheckedIOException("run " + run + ": cannot write its trace: " + e.getMessage(), e);
        } catch (TraceFormatException e) {
            throw new IllegalStateException("run " + run + ": its own trace cannot be read: " + e.getMessage(), e);
        } finally {
            if (trace != null) {
                try {
                    Files.deleteIfExists(trace);
                } catch (IOException e) {
                    // A temporary file left behind is the system's to clean.
                }
            }
        }
    }

    /**
     * Runs the scenario file {@code file} as the search runs its points, its trace into
     * {@code trace}, and measures it: for a counterexample written out, to reproduce it.
     */
    RobustnessReport runFile(Path file, Path trace) throws ScenarioException, IOException, TraceFormatException {
        String json = Files.readString(file);
        Scenario scenario = new ScenarioLoader().load(file, json);
        RunSpec spec = new RunSpec(0, "{}", file.getFileName().toString(), file, json, scenario.seed(), List.of(),
                Goal.NONE, programs);
        executor.writeTrace(spec, trace);
        return Robustness.measure(trace, search.goal(), SLACK_S);
    }

    /** A run's trace cannot give the robustness values the search asks for: a wanted variable is no number. */
    static final class Unmeasurable extends RuntimeException {
        private static final long serialVersionUID = 1L;

        Unmeasurable(String message, Throwable cause) {
            super(message, cause);
        }
    }

    /** The minimum of the objective's values in {@code report}. */
    double objective(RobustnessReport report) {
        double least = Double.POSITIVE_INFINITY;
        for (String name : search.objective()) {
            least = Math.min(least, report.value(name));
        }
        return least;
    }
}
