package org.starl.sim.check;

import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;

/**
 * What a goal asks of a run besides the semantics ({@link Robustness}); may ask nothing.
 *
 * @param deadlineS       the run should stop because every robot is done ({@code stopWhen: allDone}) by this
 *                        many seconds of virtual time; null for no deadline
 * @param wantedVariables program variables whose final value each robot should have, by name (in the
 *                        order given: it is the order of the report); a boolean counts as 1 or 0
 */
public record RobustnessGoal(Double deadlineS, Map<String, Double> wantedVariables) {
    /** No deadline and no wanted variables: the report has the semantics' values and the clearances only. */
    public static final RobustnessGoal NONE = new RobustnessGoal(null, Map.of());

    /** Checks the numbers and copies the map, keeping its order. */
    public RobustnessGoal {
        if (deadlineS != null && !Double.isFinite(deadlineS)) {
            throw new IllegalArgumentException("the deadline must be a finite number of seconds, not " + deadlineS);
        }
        Map<String, Double> copy = new LinkedHashMap<>();
        if (wantedVariables != null) {
            for (Map.Entry<String, Double> wanted : wantedVariables.entrySet()) {
                if (wanted.getKey() == null || wanted.getKey().isEmpty()) {
                    throw new IllegalArgumentException("a wanted variable needs a name");
                }
                if (wanted.getValue() == null || !Double.isFinite(wanted.getValue())) {
                    throw new IllegalArgumentException("the wanted value of '" + wanted.getKey()
                            + "' must be a finite number, not " + wanted.getValue());
                }
                copy.put(wanted.getKey(), wanted.getValue());
            }
        }
        wantedVariables = Collections.unmodifiableMap(copy);
    }
}
