package org.starl.sweep;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * What a run of the sweep must do, as data: each condition that is given must hold, and a run
 * meets the goal if all do. The conditions are the measures of docs/sweeps.md: how the run
 * ended, the time to allDone, a variable's final value at every robot, a log line seen at every
 * robot, the smallest gap between robots, no violations of the properties named.
 *
 * @param ended                how the run must end ({@code allDone} or {@code until}), or null
 * @param allDoneWithinS       allDone by this time, s, or null
 * @param variables            variable name (as {@code starl sim --record} names it, or a shared
 *                             one, {@code name[slot]} for a sharedsw slot) to its wanted final value at every robot
 * @param logged               texts each of which some log line of every robot contains
 * @param smallestGapMmAtLeast the robots' bodies never closer than this, mm, or null
 * @param noViolations         properties (D1, D2, F1, F2, A1) the checker must find no violation of
 */
public record Goal(String ended, Double allDoneWithinS, Map<String, JsonNode> variables, List<String> logged,
                   Double smallestGapMmAtLeast, List<String> noViolations) {
    /** The properties the checker judges, in the order the table's columns have them. */
    public static final List<String> PROPERTIES = List.of("D1", "D2", "F1", "F2", "A1");

    private static final ObjectMapper JSON = new ObjectMapper();

    /** The goal of no condition: every run meets it. */
    public static final Goal NONE = new Goal(null, null, Map.of(), List.of(), null, List.of());

    public Goal {
        variables = java.util.Collections.unmodifiableMap(new LinkedHashMap<>(variables));
        logged = List.copyOf(logged);
        noViolations = List.copyOf(noViolations);
    }

    /** What one run did, as far as the goal asks. */
    public record Outcome(String ended, Double allDoneS, Map<String, List<Object>> finalValues,
                          List<List<String>> logsByRobot, Double smallestGapMm, Map<String, Integer> violations) {
    }

    /**
     * This goal with {@code own}'s conditions (a scenario's) as well: a condition both give is
     * {@code own}'s, the variables and log texts of both count, and the properties of both.
     */
    public Goal with(Goal own) {
        if (own == null) {
            return this;
        }
        Map<String, JsonNode> allVariables = new LinkedHashMap<>(variables);
        allVariables.putAll(own.variables());
        List<String> allLogged = new ArrayList<>(logged);
        own.logged().stream().filter(text -> !allLogged.contains(text)).forEach(allLogged::add);
        List<String> allProperties = new ArrayList<>();
        for (String property : PROPERTIES) {
            if (noViolations.contains(property) || own.noViolations().contains(property)) {
                allProperties.add(property);
            }
        }
        return new Goal(own.ended() != null ? own.ended() : ended,
                own.allDoneWithinS() != null ? own.allDoneWithinS() : allDoneWithinS, allVariables, allLogged,
                own.smallestGapMmAtLeast() != null ? own.smallestGapMmAtLeast() : smallestGapMmAtLeast, allProperties);
    }

    /** True if the goal has no condition. */
    public boolean isEmpty() {
        return ended == null && allDoneWithinS == null && variables.isEmpty() && logged.isEmpty()
                && smallestGapMmAtLeast == null && noViolations.isEmpty();
    }

    /** The conditions {@code outcome} misses, in the order of the goal; empty if it meets the goal. */
    public List<String> missed(Outcome outcome) {
        List<String> missed = new ArrayList<>();
        if (ended != null && !ended.equals(outcome.ended())) {
            missed.add("ended " + outcome.ended() + ", not " + ended);
        }
        if (allDoneWithinS != null && (outcome.allDoneS() == null || outcome.allDoneS() > allDoneWithinS)) {
            missed.add(outcome.allDoneS() == null ? "not all done"
                    : String.format(Locale.ROOT, "all done at %.3f s, after %s s", outcome.allDoneS(), plain(allDoneWithinS)));
        }
        for (Map.Entry<String, JsonNode> wanted : variables.entrySet()) {
            List<Object> values = outcome.finalValues().get(wanted.getKey());
            int wrong = 0;
            Object example = null;
            for (Object value : values) {
                if (!same(value, wanted.getValue())) {
                    wrong++;
                    example = example == null ? value : example;
                }
            }
            if (wrong > 0) {
                missed.add(String.format(Locale.ROOT, "%s is %s at %d of %d robots, not %s", wanted.getKey(),
                        JSON.valueToTree(example), wrong, values.size(), wanted.getValue()));
            }
        }
        for (String text : logged) {
            int without = 0;
            for (List<String> lines : outcome.logsByRobot()) {
                if (lines.stream().noneMatch(line -> line.contains(text))) {
                    without++;
                }
            }
            if (without > 0) {
                missed.add(String.format(Locale.ROOT, "%d of %d robots logged no line with \"%s\"", without,
                        outcome.logsByRobot().size(), text));
            }
        }
        if (smallestGapMmAtLeast != null && outcome.smallestGapMm() != null
                && outcome.smallestGapMm() < smallestGapMmAtLeast) {
            missed.add(String.format(Locale.ROOT, "smallest gap %.3f mm, under %s mm", outcome.smallestGapMm(),
                    plain(smallestGapMmAtLeast)));
        }
        for (String property : noViolations) {
            int count = outcome.violations().getOrDefault(property, 0);
            if (count > 0) {
                missed.add(count + " " + property + " violation" + (count == 1 ? "" : "s"));
            }
        }
        return missed;
    }

    /** A final value against a wanted JSON value: numbers by value (4 is 4.0), anything else as JSON. */
    static boolean same(Object value, JsonNode wanted) {
        JsonNode actual = JSON.valueToTree(value);
        if (actual.isNumber() && wanted.isNumber()) {
            return actual.decimalValue().compareTo(wanted.decimalValue()) == 0;
        }
        return actual.equals(wanted);
    }

    private static String plain(double value) {
        return value == Math.rint(value) && Math.abs(value) < 1e15 ? Long.toString((long) value) : Double.toString(value);
    }
}
