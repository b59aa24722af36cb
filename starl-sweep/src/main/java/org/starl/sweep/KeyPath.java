package org.starl.sweep;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * The path of a scenario value a sweep overrides: keys joined by dots, each followed by any
 * number of array indices, {@code [*]} standing for every element: {@code network.loss},
 * {@code robots[1].platform}, {@code robots[*].count}, {@code world.obstacles[0].max[0]}.
 */
public record KeyPath(String text, List<Step> steps) {
    /** One step: into an object's key, or into an array's element ({@link #EVERY} for all of them). */
    public record Step(String key, int index) {
        /** True for a step into an object's key, false for one into an array's element. */
        public boolean isKey() {
            return key != null;
        }
    }

    /** The index of a {@code [*]} step. */
    public static final int EVERY = -1;

    private static final Pattern SEGMENT = Pattern.compile("([A-Za-z_][A-Za-z0-9_]*)((?:\\[(?:[0-9]{1,7}|\\*)\\])*)");
    private static final Pattern INDEX = Pattern.compile("\\[([0-9]{1,7}|\\*)\\]");

    /** {@code text} as a path, or null if it is not one. */
    public static KeyPath parse(String text) {
        List<Step> steps = new ArrayList<>();
        for (String segment : text.split("\\.", -1)) {
            Matcher m = SEGMENT.matcher(segment);
            if (!m.matches()) {
                return null;
            }
            steps.add(new Step(m.group(1), 0));
            Matcher index = INDEX.matcher(m.group(2));
            while (index.find()) {
                steps.add(new Step(null, index.group(1).equals("*") ? EVERY : Integer.parseInt(index.group(1))));
            }
        }
        return new KeyPath(text, List.copyOf(steps));
    }

    /** The first key: the scenario's top-level key this path changes. */
    public String topKey() {
        return steps.get(0).key();
    }

    /**
     * The column that holds this path's value: its keys in snake case joined by {@code _}, an
     * index as its number, {@code [*]} as {@code all}: {@code environment.windMps} is
     * {@code environment_wind_mps}, {@code robots[*].platform} is {@code robots_all_platform}.
     */
    String columnName() {
        StringBuilder name = new StringBuilder();
        for (Step step : steps) {
            String part = step.isKey() ? step.key().replaceAll("([a-z0-9])([A-Z])", "$1_$2").toLowerCase(Locale.ROOT)
                    : step.index() == EVERY ? "all" : Integer.toString(step.index());
            name.append(name.length() == 0 ? "" : "_").append(part);
        }
        String column = name.toString().replaceAll("_+", "_").replaceAll("^_|_$", "");
        return Character.isLetter(column.charAt(0)) ? column : "p_" + column;
    }

    /**
     * True if a scenario error at {@code keyPath} is about a value this path sets, a value inside
     * it, or the object that holds it (an unknown key is an error of its object: a misspelt
     * {@code network.los} is refused at {@code network}).
     */
    public boolean covers(String keyPath) {
        KeyPath other = parse(keyPath);
        if (other == null) {
            return false;
        }
        int common = Math.min(steps.size(), other.steps.size());
        if (other.steps.size() < steps.size() && other.steps.size() != steps.size() - 1) {
            return false;
        }
        for (int i = 0; i < common; i++) {
            Step mine = steps.get(i);
            Step theirs = other.steps.get(i);
            boolean same = mine.isKey() ? mine.key().equals(theirs.key())
                    : !theirs.isKey() && (mine.index() == EVERY || mine.index() == theirs.index());
            if (!same) {
                return false;
            }
        }
        return true;
    }

    /**
     * Sets the value at this path in {@code root} to {@code value} (a copy each time): missing
     * keys are added (with objects on the way), an index must exist.
     *
     * @return null, or why the path cannot be set in this scenario
     */
    public String apply(ObjectNode root, JsonNode value) {
        return apply(root, 0, value, "");
    }

    private String apply(JsonNode node, int stepIndex, JsonNode value, String done) {
        Step step = steps.get(stepIndex);
        boolean last = stepIndex == steps.size() - 1;
        if (step.isKey()) {
            if (!(node instanceof ObjectNode object)) {
                return (done.isEmpty() ? "the scenario" : done) + " is not an object, so it has no key '" + step.key() + "'";
            }
            String here = done.isEmpty() ? step.key() : done + "." + step.key();
            if (last) {
                object.set(step.key(), value.deepCopy());
                return null;
            }
            JsonNode child = object.get(step.key());
            if (child == null || child.isNull()) {
                if (!steps.get(stepIndex + 1).isKey()) {
                    return "the scenario has no " + here + " to index";
                }
                child = object.putObject(step.key());
            }
            return apply(child, stepIndex + 1, value, here);
        }
        if (!(node instanceof ArrayNode array)) {
            return done + " is not an array";
        }
        if (step.index() == EVERY) {
            if (array.isEmpty()) {
                return done + " is empty, so [*] sets nothing";
            }
            for (int i = 0; i < array.size(); i++) {
                String problem = at(array, i, stepIndex, last, value, done);
                if (problem != null) {
                    return problem;
                }
            }
            return null;
        }
        if (step.index() >= array.size()) {
            return String.format(Locale.ROOT, "%s has %d %s, so there is no [%d]", done, array.size(),
                    array.size() == 1 ? "entry" : "entries", step.index());
        }
        return at(array, step.index(), stepIndex, last, value, done);
    }

    private String at(ArrayNode array, int i, int stepIndex, boolean last, JsonNode value, String done) {
        if (last) {
            array.set(i, value.deepCopy());
            return null;
        }
        return apply(array.get(i), stepIndex + 1, value, done + "[" + i + "]");
    }
}
