package org.starl.sweep;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import org.starl.json.JsonLocator;
import org.starl.json.StrictJson;
import org.starl.sim.json.StrictRecords;
import org.starl.sim.scenario.ScenarioException;
import org.starl.sim.scenario.ScenarioLoader;

/**
 * Reads and checks a sweep file (docs/sweeps.md) as strictly as a scenario, and expands it into
 * its runs ({@link RunExpansion}), so a bad value of any axis is refused before any run starts,
 * at its line in the sweep file.
 */
public final class SweepLoader {
    private static final JsonFactory FACTORY = SweepLimits.READ_LIMITS.newFactory();
    private static final StrictJson<SweepException> JSON = new StrictJson<>(FACTORY, SweepException::new);
    private static final StrictRecords<SweepException> RECORDS = new StrictRecords<>(JSON);
    private static final ObjectMapper TREES = new ObjectMapper(FACTORY);
    private static final Set<String> NOT_SWEPT = Set.of("name", "seed");

    /** Loads, checks and expands {@code file}. */
    public Sweep load(Path file) throws SweepException {
        String json = JSON.read(file, SweepLimits.MAX_FILE_BYTES, "a sweep file has at most %,d (1 MiB)");
        if (json.isBlank()) {
            throw new SweepException(file, 1, 1, "", "the file is empty; a sweep is a JSON object");
        }
        SweepFile raw = RECORDS.parse(file, json, SweepFile.class);
        if (raw == null) {
            throw new SweepException(file, 1, 1, "", "a sweep is a JSON object, not null");
        }
        return new Checker(file, new JsonLocator(FACTORY, json)).check(raw);
    }

    /**
     * An error about the value at {@code keyPath} of the sweep file {@code file}, found again in
     * the file for its line and column; for checks made after loading (the goal's variables).
     */
    static SweepException at(Path file, String keyPath, String message) {
        JsonLocation at = null;
        try {
            at = new JsonLocator(FACTORY, java.nio.file.Files.readString(file)).findKey(keyPath);
        } catch (java.io.IOException | RuntimeException e) {
            // Without the file the error still names the file and the key.
        }
        return new SweepException(file, at == null ? 0 : at.getLineNr(), at == null ? 0 : at.getColumnNr(), keyPath,
                message);
    }

    /** Checks a parsed file with the location of each key at hand. */
    private static final class Checker {
        private final Path file;
        private final JsonLocator locations;

        Checker(Path file, JsonLocator locations) {
            this.file = file;
            this.locations = locations;
        }

        /** An error at the value of {@code keyPath}. */
        private SweepException error(String keyPath, String message) {
            JsonLocation at = locations.find(keyPath);
            return new SweepException(file, at == null ? 0 : at.getLineNr(), at == null ? 0 : at.getColumnNr(), keyPath,
                    message);
        }

        /** An error at the key of {@code keyPath} itself. */
        private SweepException keyError(String keyPath, String message) {
            JsonLocation at = locations.findKey(keyPath);
            return new SweepException(file, at == null ? 0 : at.getLineNr(), at == null ? 0 : at.getColumnNr(), keyPath,
                    message);
        }

        Sweep check(SweepFile raw) throws SweepException {
            String name = raw.name();
            if (name == null || !name.matches("[A-Za-z0-9][A-Za-z0-9._-]{0,99}")) {
                throw error(name == null ? "" : "name", "a sweep needs a name (letters, digits, '.', '_' and '-', at most "
                        + "100), not " + StrictJson.quote(name));
            }
            Goal goal = raw.goal() == null ? Goal.NONE : goal(raw.goal(), "goal");
            List<BaseScenario> scenarios = scenarios(raw.scenarios(), goal, raw.goal() == null);
            List<Long> seeds = seeds(raw.seeds());
            Teams teams = teams(raw.teams());
            List<Axis> axes = axes(raw.axes());
            List<Column> parameters = parameterColumns(teams, axes);
            long runs = (long) scenarios.size() * (teams == null ? 1 : teams.size()) * seeds.size();
            for (Axis axis : axes) {
                runs *= axis.size();
                if (runs > SweepLimits.MAX_RUNS) {
                    break;
                }
            }
            if (runs > SweepLimits.MAX_RUNS) {
                throw error("", String.format(Locale.ROOT, "the sweep has more than %,d runs; split it",
                        SweepLimits.MAX_RUNS));
            }
            return new Sweep(name, file, scenarios.stream().map(BaseScenario::file).toList(), goal,
                    new RowSchema(parameters), new RunExpansion(this::error, this::keyError).expand(scenarios, teams, axes, seeds));
        }

        private List<BaseScenario> scenarios(List<SweepFile.ScenarioEntry> entries, Goal sweepGoal, boolean noSweepGoal)
                throws SweepException {
            if (entries == null || entries.isEmpty()) {
                throw error(entries == null ? "" : "scenarios", "a sweep needs 'scenarios': a list of scenario files, "
                        + "relative to the sweep file");
            }
            limit("scenarios", entries.size());
            Path dir = file.toAbsolutePath().getParent();
            List<BaseScenario> scenarios = new ArrayList<>();
            Set<String> seen = new HashSet<>();
            for (int i = 0; i < entries.size(); i++) {
                String at = "scenarios[" + i + "]";
                SweepFile.ScenarioEntry entry = entries.get(i);
                String named = entry == null ? null : entry.file();
                if (named == null || named.isBlank()) {
                    throw error(at, "expected the path of a scenario file, found " + StrictJson.quote(named));
                }
                if (!seen.add(named)) {
                    throw error(at, "'" + named + "' is named twice");
                }
                Path scenarioFile;
                try {
                    scenarioFile = dir.resolve(named).normalize();
                } catch (java.nio.file.InvalidPathException e) {
                    throw error(at, "not a file path: " + e.getMessage());
                }
                try {
                    // Loaded as starl sim would, so its own errors are found at its own lines.
                    new ScenarioLoader().load(scenarioFile);
                    ObjectNode tree = (ObjectNode) TREES.readTree(scenarioFile.toFile());
                    Goal goal = entry.goal() == null ? sweepGoal : sweepGoal.with(goal(entry.goal(), at + ".goal"));
                    if (goal.isEmpty()) {
                        throw error(noSweepGoal ? at : "goal", noSweepGoal ? "the runs of " + named + " have no goal: "
                                + "give the sweep a 'goal', or this scenario one ({\"file\": ..., \"goal\": {...}})"
                                : "the goal has no condition; known: ended, allDoneWithinS, variables, logged, "
                                + "smallestGapMmAtLeast, noViolations");
                    }
                    scenarios.add(new BaseScenario(named, scenarioFile, tree, goal));
                } catch (ScenarioException e) {
                    throw error(at, e.getMessage());
                } catch (java.io.IOException e) {
                    throw error(at, "cannot read " + scenarioFile + ": " + e.getMessage());
                }
            }
            return scenarios;
        }

        private List<Long> seeds(SweepFile.Seeds seeds) throws SweepException {
            if (seeds == null) {
                throw error("", "a sweep needs 'seeds': {\"from\": 1, \"to\": 10} (both included)");
            }
            if (seeds.from() == null || seeds.to() == null) {
                throw error("seeds", "'seeds' needs both 'from' and 'to' (both included)");
            }
            if (seeds.to() < seeds.from()) {
                throw error("seeds.to", "'to' (" + seeds.to() + ") is below 'from' (" + seeds.from() + ")");
            }
            if (seeds.to() - seeds.from() >= SweepLimits.MAX_RUNS) {
                throw error("seeds", String.format(Locale.ROOT, "more than %,d seeds", SweepLimits.MAX_RUNS));
            }
            List<Long> list = new ArrayList<>();
            for (long seed = seeds.from(); seed <= seeds.to(); seed++) {
                list.add(seed);
            }
            return list;
        }

        private Teams teams(LinkedHashMap<String, List<String>> teams) throws SweepException {
            if (teams == null) {
                return null;
            }
            if (teams.isEmpty()) {
                throw error("teams", "'teams' is empty; leave it out to keep each scenario's platforms");
            }
            limit("teams", teams.size());
            List<String> names = new ArrayList<>();
            List<List<String>> platforms = new ArrayList<>();
            for (Map.Entry<String, List<String>> team : teams.entrySet()) {
                String at = "teams." + team.getKey();
                if (!team.getKey().matches("[A-Za-z0-9][A-Za-z0-9._-]{0,99}")) {
                    throw keyError(at, "a team's name is letters, digits, '.', '_' and '-', not '" + team.getKey() + "'");
                }
                List<String> list = team.getValue();
                if (list == null || list.isEmpty() || list.contains(null)) {
                    throw error(at, "a team is a list of platform names, which its robots take in turn");
                }
                names.add(team.getKey());
                platforms.add(List.copyOf(list));
            }
            return new Teams(List.copyOf(names), List.copyOf(platforms));
        }

        private List<Axis> axes(List<LinkedHashMap<String, List<JsonNode>>> raw) throws SweepException {
            if (raw == null) {
                return List.of();
            }
            limit("axes", raw.size());
            List<Axis> axes = new ArrayList<>();
            Set<String> columns = new HashSet<>();
            for (int i = 0; i < raw.size(); i++) {
                String at = "axes[" + i + "]";
                Map<String, List<JsonNode>> group = raw.get(i);
                if (group == null || group.isEmpty()) {
                    throw error(at, "an axis is an object of key paths, each with its list of values, e.g. "
                            + "{\"network.loss\": [0, 0.1, 0.3]}");
                }
                List<KeyPath> paths = new ArrayList<>();
                List<List<JsonNode>> values = new ArrayList<>();
                for (Map.Entry<String, List<JsonNode>> entry : group.entrySet()) {
                    String here = at + "." + entry.getKey();
                    KeyPath path = KeyPath.parse(entry.getKey());
                    if (path == null) {
                        throw keyError(here, "not a key path of a scenario ('network.loss', 'robots[0].platform', "
                                + "'robots[*].count')");
                    }
                    if (NOT_SWEPT.contains(path.topKey()) && path.steps().size() == 1) {
                        throw keyError(here, "'" + path.topKey() + "' is not swept: "
                                + (path.topKey().equals("seed") ? "the sweep's 'seeds' are the runs' seeds"
                                : "a run keeps its scenario's name"));
                    }
                    if (!columns.add(path.columnName())) {
                        throw keyError(here, "swept twice (or as another path of the same column, "
                                + path.columnName() + ")");
                    }
                    List<JsonNode> list = entry.getValue();
                    if (list == null || list.isEmpty()) {
                        throw error(here, "an axis needs a non-empty list of values");
                    }
                    limit(here, list.size());
                    for (int k = 0; k < list.size(); k++) {
                        if (list.get(k) == null || list.get(k).isNull()) {
                            throw error(here + "[" + k + "]", "null is not a value to set; leave the key out instead");
                        }
                    }
                    if (!values.isEmpty() && list.size() != values.get(0).size()) {
                        throw error(here, String.format(Locale.ROOT, "%d values, but %s has %d: the key paths of one "
                                + "axis are taken together, so they need as many values each (put them in separate "
                                + "axes to cross them)", list.size(), paths.get(0).text(), values.get(0).size()));
                    }
                    paths.add(path);
                    values.add(List.copyOf(list));
                }
                axes.add(new Axis(at, List.copyOf(paths), List.copyOf(values)));
            }
            return axes;
        }

        private Goal goal(SweepFile.Goal raw, String at) throws SweepException {
            if (raw.ended() != null && !raw.ended().equals("allDone") && !raw.ended().equals("until")) {
                throw error(at + ".ended", "'ended' is \"allDone\" or \"until\", not " + StrictJson.quote(raw.ended()));
            }
            if (raw.allDoneWithinS() != null && !(raw.allDoneWithinS() > 0 && raw.allDoneWithinS() < 1e9)) {
                throw error(at + ".allDoneWithinS", "a positive number of seconds, not " + raw.allDoneWithinS());
            }
            if (raw.smallestGapMmAtLeast() != null && !Double.isFinite(raw.smallestGapMmAtLeast())) {
                throw error(at + ".smallestGapMmAtLeast", "a finite number of millimetres");
            }
            Map<String, JsonNode> variables = raw.variables() == null ? Map.of() : raw.variables();
            for (Map.Entry<String, JsonNode> variable : variables.entrySet()) {
                if (!variable.getKey().matches("[A-Za-z_][A-Za-z0-9_]*(\\[[0-9]{1,7}\\])?")) {
                    throw keyError(at + ".variables." + variable.getKey(), "not a variable's name (or name[slot] of a "
                            + "sharedsw slot)");
                }
                if (variable.getValue() == null || variable.getValue().isNull()) {
                    throw error(at + ".variables." + variable.getKey(), "the wanted final value, not null");
                }
            }
            List<String> logged = raw.logged() == null ? List.of() : raw.logged();
            for (int i = 0; i < logged.size(); i++) {
                if (logged.get(i) == null || logged.get(i).isEmpty()) {
                    throw error(at + ".logged[" + i + "]", "a text some log line of every robot must contain");
                }
            }
            List<String> properties = raw.noViolations() == null ? List.of() : raw.noViolations();
            for (int i = 0; i < properties.size(); i++) {
                if (!Goal.PROPERTIES.contains(properties.get(i))) {
                    throw error(at + ".noViolations[" + i + "]", "one of D1, D2, F1, F2, A1, not "
                            + StrictJson.quote(properties.get(i)));
                }
            }
            return new Goal(raw.ended(), raw.allDoneWithinS(), variables, logged, raw.smallestGapMmAtLeast(), properties);
        }

        private static List<Column> parameterColumns(Teams teams, List<Axis> axes) {
            List<Column> columns = new ArrayList<>();
            if (teams != null) {
                columns.add(new Column("team_name", Column.Type.VARCHAR, "the sweep's team (its 'teams' key)"));
            }
            for (Axis axis : axes) {
                for (int p = 0; p < axis.paths().size(); p++) {
                    boolean numbers = axis.values().get(p).stream().allMatch(JsonNode::isNumber);
                    columns.add(new Column(axis.paths().get(p).columnName(),
                            numbers ? Column.Type.DOUBLE : Column.Type.VARCHAR, "the value of " + axis.paths().get(p).text()));
                }
            }
            return columns;
        }

        private void limit(String at, int size) throws SweepException {
            if (size > SweepLimits.MAX_ENTRIES) {
                throw error(at, String.format(Locale.ROOT, "%,d entries; at most %,d", size, SweepLimits.MAX_ENTRIES));
            }
        }
    }
}
