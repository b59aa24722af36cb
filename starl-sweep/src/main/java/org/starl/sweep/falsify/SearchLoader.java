package org.starl.sweep.falsify;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.starl.json.JsonDocument;
import org.starl.json.JsonLocator;
import org.starl.json.StrictJson;
import org.starl.sim.check.Robustness;
import org.starl.sim.check.RobustnessGoal;
import org.starl.sim.scenario.ScenarioException;
import org.starl.sim.scenario.ScenarioLimits;
import org.starl.sim.scenario.ScenarioLoader;
import org.starl.sweep.KeyPath;

/**
 * Reads and checks a search file (docs/falsify.md) as strictly as a sweep file: unknown and
 * duplicate keys, wrong types, nulls, numbers that are not finite and trailing text are errors
 * at their line and column with the key path. Then the box is checked against the scenario:
 * every key path must be settable, and the scenario loader must accept the box's centre, each
 * parameter's two ends (the others at the centre) and, for a small box, every corner; a value it
 * refuses is an error at that parameter in the search file. Nothing runs until all of this holds.
 */
public final class SearchLoader {
    private static final JsonFactory FACTORY = SearchLimits.READ_LIMITS.newFactory();
    private static final StrictJson<SearchException> JSON = new StrictJson<>(SearchLimits.READ_LIMITS,
            SearchException::new);
    private static final ObjectMapper TREES = new ObjectMapper();
    private static final List<String> KEYS = List.of("parameters", "objective", "deadlineS", "want", "method",
            "budget", "searches", "seed", "stopAtFirst");

    /** The budget of a search file that gives none. */
    public static final int DEFAULT_BUDGET = 100;
    /** The CMA-ES searches side by side of a search file that gives no number. */
    public static final int DEFAULT_SEARCHES = 1;
    /** The search's own seed of a search file that gives none. */
    public static final long DEFAULT_SEED = 1;

    /** Loads and checks {@code searchFile}, a search of the scenario {@code scenarioFile}. */
    public Search load(Path searchFile, Path scenarioFile) throws SearchException {
        String json = JSON.read(searchFile, SearchLimits.MAX_FILE_BYTES, "a search file has at most %,d (1 MiB)");
        JsonDocument<SearchException> document = JSON.document(searchFile, json, "a search");
        ObjectNode root = (ObjectNode) JSON.tree(searchFile, json);
        return new Checker(searchFile, document, new JsonLocator(FACTORY, json)).check(root, scenarioFile);
    }

    /**
     * An error about the value at {@code keyPath} of the search file {@code file}, found again in
     * the file for its line and column; for checks made after loading (the wanted variables).
     */
    static SearchException at(Path file, String keyPath, String message) {
        JsonLocation at = null;
        try {
            at = new JsonLocator(FACTORY, Files.readString(file)).findKey(keyPath);
        } catch (IOException | RuntimeException e) {
            // Without the file the error still names the file and the key.
        }
        return new SearchException(file, at == null ? 0 : at.getLineNr(), at == null ? 0 : at.getColumnNr(), keyPath,
                message);
    }

    /** Checks a parsed file with the location of each key at hand. */
    private static final class Checker {
        private final Path file;
        private final JsonDocument<SearchException> document;
        private final JsonLocator locations;

        Checker(Path file, JsonDocument<SearchException> document, JsonLocator locations) {
            this.file = file;
            this.document = document;
            this.locations = locations;
        }

        private SearchException error(String keyPath, String message) {
            return document.error(keyPath, message);
        }

        private SearchException keyError(String keyPath, String message) {
            JsonLocation at = locations.findKey(keyPath);
            return new SearchException(file, at == null ? 0 : at.getLineNr(), at == null ? 0 : at.getColumnNr(), keyPath,
                    message);
        }

        Search check(ObjectNode root, Path scenarioFile) throws SearchException {
            document.fields().only(KEYS.toArray(String[]::new));
            for (String key : KEYS) {
                if (root.has(key) && root.get(key).isNull()) {
                    throw error(key, "null is not a value here; leave the key out for its default");
                }
            }
            Double deadlineS = optionalNumber(root, "deadlineS");
            if (deadlineS != null && !(deadlineS > 0 && deadlineS <= ScenarioLimits.MAX_TIME_S)) {
                throw error("deadlineS", String.format(Locale.ROOT, "a deadline is a positive number of seconds, at "
                        + "most %,.0f, not %s", ScenarioLimits.MAX_TIME_S, plain(deadlineS)));
            }
            RobustnessGoal goal = new RobustnessGoal(deadlineS, want(root.get("want")));
            List<String> objective = objective(root.get("objective"), goal);
            Method method = method(root.get("method"));
            int budget = integer(root, "budget", DEFAULT_BUDGET, 1, SearchLimits.MAX_BUDGET);
            int searches = integer(root, "searches", DEFAULT_SEARCHES, 1, SearchLimits.MAX_SEARCHES);
            long seed = DEFAULT_SEED;
            if (root.has("seed")) {
                JsonNode value = root.get("seed");
                if (!value.isIntegralNumber() || !value.canConvertToLong()) {
                    throw error("seed", "expected an integer (64 bits), found " + describe(value));
                }
                seed = value.longValue();
            }
            boolean stopAtFirst = false;
            if (root.has("stopAtFirst")) {
                if (!root.get("stopAtFirst").isBoolean()) {
                    throw error("stopAtFirst", "expected true or false, found " + describe(root.get("stopAtFirst")));
                }
                stopAtFirst = root.get("stopAtFirst").booleanValue();
            }
            List<Parameter> parameters = parameters(root.get("parameters"));
            ObjectNode scenario = scenario(scenarioFile);
            checkBox(scenarioFile, scenario, parameters, new ArrayList<>(goal.wantedVariables().keySet()));
            return new Search(file, scenarioFile, scenario, parameters, objective, goal, method, budget, searches, seed,
                    stopAtFirst);
        }

        private List<Parameter> parameters(JsonNode node) throws SearchException {
            if (node == null) {
                throw error("", "a search needs 'parameters': an object of key paths, each with its [low, high], e.g. "
                        + "{\"environment.windMps\": [0, 8]}");
            }
            if (!node.isObject() || node.isEmpty()) {
                throw error("parameters", "an object of key paths, each with its [low, high], e.g. "
                        + "{\"environment.windMps\": [0, 8]}; found " + describe(node));
            }
            if (node.size() > SearchLimits.MAX_PARAMETERS) {
                throw error("parameters", String.format(Locale.ROOT, "%,d parameters; at most %,d", node.size(),
                        SearchLimits.MAX_PARAMETERS));
            }
            List<Parameter> parameters = new ArrayList<>();
            Iterator<Map.Entry<String, JsonNode>> entries = node.fields();
            while (entries.hasNext()) {
                Map.Entry<String, JsonNode> entry = entries.next();
                String at = "parameters." + entry.getKey();
                KeyPath path = KeyPath.parse(entry.getKey());
                if (path == null) {
                    throw keyError(at, "not a key path of a scenario ('environment.windMps', 'robots[0].start[0]', "
                            + "'robots[*].heading')");
                }
                if ((path.topKey().equals("name") || path.topKey().equals("seed")) && path.steps().size() == 1) {
                    throw keyError(at, "'" + path.topKey() + "' is not a number to search: "
                            + (path.topKey().equals("seed") ? "the runs keep the scenario's seed"
                            : "a run keeps its scenario's name"));
                }
                JsonNode range = entry.getValue();
                if (!range.isArray() || range.size() != 2) {
                    throw error(at, "a parameter is its range, [low, high]; found " + describe(range));
                }
                double[] ends = new double[2];
                for (int k = 0; k < 2; k++) {
                    JsonNode end = range.get(k);
                    if (!end.isNumber()) {
                        throw error(at + "[" + k + "]", "expected a number, found " + describe(end));
                    }
                    if (!Double.isFinite(end.doubleValue())) {
                        throw error(at + "[" + k + "]", "a finite number, not " + end.asText());
                    }
                    ends[k] = end.doubleValue();
                }
                if (!(ends[0] < ends[1])) {
                    throw error(at, "the range's low end must be below its high end: [" + plain(ends[0]) + ", "
                            + plain(ends[1]) + "]");
                }
                parameters.add(new Parameter(path, ends[0], ends[1]));
            }
            return parameters;
        }

        private Map<String, Double> want(JsonNode node) throws SearchException {
            Map<String, Double> wanted = new LinkedHashMap<>();
            if (node == null) {
                return wanted;
            }
            if (!node.isObject()) {
                throw error("want", "an object of program variables, each with the number wanted at the end, e.g. "
                        + "{\"leg\": 4}; found " + describe(node));
            }
            Iterator<Map.Entry<String, JsonNode>> entries = node.fields();
            while (entries.hasNext()) {
                Map.Entry<String, JsonNode> entry = entries.next();
                String at = "want." + entry.getKey();
                if (!entry.getKey().matches("[A-Za-z_][A-Za-z0-9_]*")) {
                    throw keyError(at, "not the name of a program variable");
                }
                JsonNode value = entry.getValue();
                if (!value.isNumber()) {
                    throw error(at, "expected the number wanted at the end, found " + describe(value));
                }
                if (!Double.isFinite(value.doubleValue())) {
                    throw error(at, "a finite number, not " + value.asText());
                }
                wanted.put(entry.getKey(), value.doubleValue());
            }
            return wanted;
        }

        private List<String> objective(JsonNode node, RobustnessGoal goal) throws SearchException {
            List<String> known = Robustness.names(goal);
            if (node == null) {
                throw error("", "a search needs an 'objective': a robustness value, or a list of them whose minimum "
                        + "counts; known: " + String.join(", ", known));
            }
            List<String> names = new ArrayList<>();
            if (node.isTextual()) {
                names.add(checkName(node.textValue(), "objective", known));
                return names;
            }
            if (!node.isArray() || node.isEmpty()) {
                throw error("objective", "a robustness value's name, or a non-empty list of them; found "
                        + describe(node));
            }
            for (int i = 0; i < node.size(); i++) {
                String at = "objective[" + i + "]";
                JsonNode name = node.get(i);
                if (!name.isTextual()) {
                    throw error(at, "expected a robustness value's name, found " + describe(name));
                }
                if (names.contains(name.textValue())) {
                    throw error(at, "'" + name.textValue() + "' is named twice");
                }
                names.add(checkName(name.textValue(), at, known));
            }
            return names;
        }

        private String checkName(String name, String at, List<String> known) throws SearchException {
            if (!known.contains(name)) {
                String hint = name.equals("goalSlack") ? " (goalSlack needs a 'deadlineS')"
                        : name.startsWith("variable:") ? " (a variable:NAME needs NAME in 'want')" : "";
                throw error(at, "no robustness value " + StrictJson.quote(name) + hint + "; known: "
                        + String.join(", ", known));
            }
            return name;
        }

        private Method method(JsonNode node) throws SearchException {
            if (node == null) {
                return Method.cmaes;
            }
            if (node.isTextual()) {
                for (Method method : Method.values()) {
                    if (method.name().equals(node.textValue())) {
                        return method;
                    }
                }
            }
            throw error("method", "\"cmaes\" or \"random\", not " + describe(node));
        }

        private Double optionalNumber(ObjectNode root, String key) throws SearchException {
            if (!root.has(key)) {
                return null;
            }
            JsonNode value = root.get(key);
            if (!value.isNumber()) {
                throw error(key, "expected a number, found " + describe(value));
            }
            if (!Double.isFinite(value.doubleValue())) {
                throw error(key, "a finite number, not " + value.asText());
            }
            return value.doubleValue();
        }

        private int integer(ObjectNode root, String key, int otherwise, int least, int most) throws SearchException {
            if (!root.has(key)) {
                return otherwise;
            }
            JsonNode value = root.get(key);
            if (!value.isIntegralNumber()) {
                throw error(key, "expected an integer, found " + describe(value));
            }
            if (!value.canConvertToInt() || value.intValue() < least || value.intValue() > most) {
                throw error(key, String.format(Locale.ROOT, "from %,d to %,d, not %s", least, most, value.asText()));
            }
            return value.intValue();
        }

        private ObjectNode scenario(Path scenarioFile) throws SearchException {
            try {
                // Loaded as starl sim would, so its own errors are found at its own lines.
                new ScenarioLoader().load(scenarioFile);
                return (ObjectNode) TREES.readTree(scenarioFile.toFile());
            } catch (ScenarioException e) {
                throw new SearchException(e.getMessage());
            } catch (IOException e) {
                throw new SearchException(scenarioFile, 0, 0, "", "cannot read the scenario: " + e.getMessage());
            }
        }

        /**
         * Loads the box's centre, each parameter's ends with the others at the centre, and with few
         * parameters every corner, as starl sim would: a value the scenario refuses is an error at
         * its parameter.
         */
        private void checkBox(Path scenarioFile, ObjectNode scenario, List<Parameter> parameters, List<String> recorded)
                throws SearchException {
            int d = parameters.size();
            double[] centre = new double[d];
            java.util.Arrays.fill(centre, 0.5);
            check(scenarioFile, scenario, parameters, recorded, centre, -1);
            for (int i = 0; i < d; i++) {
                for (int end = 0; end < 2; end++) {
                    double[] unit = centre.clone();
                    unit[i] = end;
                    check(scenarioFile, scenario, parameters, recorded, unit, i);
                }
            }
            if (d <= SearchLimits.MAX_CORNER_CHECK_PARAMETERS) {
                for (int corner = 0; corner < (1 << d); corner++) {
                    double[] unit = new double[d];
                    for (int i = 0; i < d; i++) {
                        unit[i] = (corner >> i) & 1;
                    }
                    check(scenarioFile, scenario, parameters, recorded, unit, -1);
                }
            }
        }

        /** Loads the scenario at {@code unit}; {@code moved} is the one parameter not at its centre, or -1. */
        private void check(Path scenarioFile, ObjectNode scenario, List<Parameter> parameters, List<String> recorded,
                           double[] unit, int moved) throws SearchException {
            double[] values = new double[parameters.size()];
            for (int i = 0; i < values.length; i++) {
                values[i] = parameters.get(i).at(unit[i]);
            }
            String named = scenarioFile.getFileName().toString();
            ObjectNode tree;
            try {
                tree = Candidates.scenario(scenario, parameters, values, recorded);
            } catch (IllegalArgumentException e) {
                // Which path failed: the first whose own application fails.
                for (Parameter parameter : parameters) {
                    String problem = parameter.path().apply(scenario.deepCopy(), com.fasterxml.jackson.databind.node
                            .DoubleNode.valueOf(parameter.low()));
                    if (problem != null) {
                        throw keyError("parameters." + parameter.path().text(), "in " + named + ": " + problem);
                    }
                }
                throw error("parameters", "in " + named + ": " + e.getMessage());
            }
            try {
                new ScenarioLoader().load(scenarioFile, tree.toPrettyString());
            } catch (ScenarioException e) {
                throw culprit(named, parameters, unit, values, moved, e);
            }
        }

        private SearchException culprit(String named, List<Parameter> parameters, double[] unit, double[] values,
                                        int moved, ScenarioException e) {
            String why = (e.keyPath().isEmpty() ? "" : e.keyPath() + ": ") + e.problem();
            for (int i = 0; i < parameters.size(); i++) {
                KeyPath path = parameters.get(i).path();
                boolean unknownTopKey = e.keyPath().isEmpty() && e.problem().startsWith("unknown key '"
                        + path.topKey() + "'");
                if ((moved < 0 || moved == i) && (unknownTopKey || path.covers(e.keyPath()))) {
                    if (e.problem().startsWith("unknown key '")) {
                        // The path names a key the scenario format has not: the key is wrong, not its value.
                        return keyError("parameters." + path.text(), "in " + named + ": " + why);
                    }
                    String at = "parameters." + path.text() + (unit[i] == 0 ? "[0]" : unit[i] == 1 ? "[1]" : "");
                    String which = unit[i] == 0 ? "its low end" : unit[i] == 1 ? "its high end" : "its centre";
                    return error(at, "in " + named + ", " + which + " " + plain(values[i]) + " is refused"
                            + (moved < 0 && unit[i] != 0.5 ? " (at a corner of the box)" : "") + ": " + why);
                }
            }
            if (moved >= 0) {
                Parameter parameter = parameters.get(moved);
                return error("parameters." + parameter.path().text() + (unit[moved] == 0 ? "[0]" : "[1]"), "in "
                        + named + ", with this parameter at " + plain(values[moved]) + " and the others at their "
                        + "centres, the scenario is refused: " + why);
            }
            return error("parameters", "in " + named + ", " + (isCentre(unit) ? "the box's centre" : "a corner of the "
                    + "box") + " is refused: " + why);
        }

        private static boolean isCentre(double[] unit) {
            for (double u : unit) {
                if (u != 0.5) {
                    return false;
                }
            }
            return true;
        }
    }

    /** A value as a message shows it: a string quoted, an object or array by kind, a number as written. */
    private static String describe(JsonNode value) {
        if (value == null || value.isNull()) {
            return "null";
        }
        if (value.isObject()) {
            return "an object";
        }
        if (value.isArray()) {
            return "an array";
        }
        return value.toString();
    }

    /** A number in the fewest digits that give it back, without an exponent where it is whole. */
    static String plain(double value) {
        return value == Math.rint(value) && Math.abs(value) < 1e15 ? Long.toString((long) value) : Double.toString(value);
    }
}
