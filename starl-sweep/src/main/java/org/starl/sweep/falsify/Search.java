package org.starl.sweep.falsify;

import com.fasterxml.jackson.databind.node.ObjectNode;
import java.nio.file.Path;
import java.util.List;
import org.starl.sim.check.RobustnessGoal;

/**
 * A checked search: the scenario whose box of values it searches, the robustness values whose
 * minimum is its objective, and how it searches. Made by {@link SearchLoader}.
 *
 * @param file         the search file
 * @param scenarioFile the scenario file
 * @param scenario     the scenario's JSON, to which each run's values are applied (on a copy)
 * @param parameters   the box, in the order the search file gives it
 * @param objective    the robustness values whose minimum is the objective, each once
 * @param goal         the deadline and wanted variables the robustness values measure against
 * @param method       how points are picked
 * @param budget       runs in all, from 1 to {@link SearchLimits#MAX_BUDGET}
 * @param searches     CMA-ES searches side by side, from 1 to {@link SearchLimits#MAX_SEARCHES}
 * @param seed         the search's own seed (the runs keep the scenario's)
 * @param stopAtFirst  stop at the first run whose objective is negative
 */
public record Search(Path file, Path scenarioFile, ObjectNode scenario, List<Parameter> parameters, List<String> objective,
                     RobustnessGoal goal, Method method, int budget, int searches, long seed, boolean stopAtFirst) {
    public Search {
        scenario = scenario.deepCopy();
        parameters = List.copyOf(parameters);
        objective = List.copyOf(objective);
    }

    @Override
    public ObjectNode scenario() {
        return scenario.deepCopy();
    }

    /** This search by {@code other} method. */
    public Search withMethod(Method other) {
        return new Search(file, scenarioFile, scenario, parameters, objective, goal, other, budget, searches, seed,
                stopAtFirst);
    }

    /** This search with a budget of {@code runs}, from 1 to {@link SearchLimits#MAX_BUDGET}. */
    public Search withBudget(int runs) {
        if (runs < 1 || runs > SearchLimits.MAX_BUDGET) {
            throw new IllegalArgumentException("a budget is from 1 to " + SearchLimits.MAX_BUDGET + " runs, not " + runs);
        }
        return new Search(file, scenarioFile, scenario, parameters, objective, goal, method, runs, searches, seed,
                stopAtFirst);
    }

    /** This search with its own seed {@code other}. */
    public Search withSeed(long other) {
        return new Search(file, scenarioFile, scenario, parameters, objective, goal, method, budget, searches, other,
                stopAtFirst);
    }

    /** This search, stopping at its first counterexample or not. */
    public Search withStopAtFirst(boolean stop) {
        return new Search(file, scenarioFile, scenario, parameters, objective, goal, method, budget, searches, seed, stop);
    }

    /** The scenario values at {@code unit}, a point of [0, 1]^d: each parameter's {@link Parameter#at}. */
    public double[] valuesAt(double[] unit) {
        double[] values = new double[parameters.size()];
        for (int i = 0; i < values.length; i++) {
            values[i] = parameters.get(i).at(unit[i]);
        }
        return values;
    }
}
