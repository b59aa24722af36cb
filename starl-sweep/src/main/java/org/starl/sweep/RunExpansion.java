package org.starl.sweep;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import com.fasterxml.jackson.databind.node.TextNode;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import org.starl.sim.scenario.Scenario;
import org.starl.sim.scenario.ScenarioException;
import org.starl.sim.scenario.ScenarioLoader;

/**
 * A checked sweep file's runs: scenarios × teams × axes × seeds, the seeds changing fastest,
 * the last axis next. Each variant (a scenario with one team and one step of every axis) is
 * loaded and checked as {@code starl sim} would, so a value the scenario refuses is an error at
 * that value in the sweep file, before any run starts.
 */
final class RunExpansion {
    /** Makes an error at a place of the sweep file. */
    interface Error {
        SweepException at(String keyPath, String message);
    }

    private final Error atValue;
    private final Error atKey;

    /** Errors at a value of the sweep file by {@code atValue}, at a key itself by {@code atKey}. */
    RunExpansion(Error atValue, Error atKey) {
        this.atValue = atValue;
        this.atKey = atKey;
    }

    List<RunSpec> expand(List<BaseScenario> scenarios, Teams teams, List<Axis> axes, List<Long> seeds)
            throws SweepException {
        List<RunSpec> runs = new ArrayList<>();
        int teamCount = teams == null ? 1 : teams.size();
        for (BaseScenario base : scenarios) {
            for (int team = 0; team < teamCount; team++) {
                int[] step = new int[axes.size()];
                do {
                    Variant variant = variant(base, teams, team, axes, step);
                    for (long seed : seeds) {
                        runs.add(new RunSpec(runs.size(), key(base.named(), variant, seed), base.named(), base.file(),
                                variant.json(), seed, variant.parameters(), base.goal(), variant.programs()));
                    }
                } while (next(step, axes));
            }
        }
        return runs;
    }

    /** A scenario with one team and one step of every axis applied: its JSON, its settings, its table values. */
    private record Variant(String json, ObjectNode settings, List<Object> parameters, List<Path> programs) {
    }

    private Variant variant(BaseScenario base, Teams teams, int team, List<Axis> axes, int[] step)
            throws SweepException {
        ObjectNode tree = base.tree().deepCopy();
        ObjectNode settings = JsonNodeFactory.instance.objectNode();
        List<Object> parameters = new ArrayList<>();
        if (teams != null) {
            String teamName = teams.names().get(team);
            settings.put("team", teamName);
            parameters.add(teamName);
            JsonNode robots = tree.get("robots");
            if (robots == null || !robots.isArray() || robots.isEmpty()) {
                throw atValue.at("teams." + teamName, "the scenario " + base.named() + " has no robots entries to give "
                        + "this team's platforms");
            }
            List<String> platforms = teams.platforms().get(team);
            for (int i = 0; i < robots.size(); i++) {
                if (robots.get(i) instanceof ObjectNode robot) {
                    robot.set("platform", TextNode.valueOf(platforms.get(i % platforms.size())));
                }
            }
        }
        for (int a = 0; a < axes.size(); a++) {
            Axis axis = axes.get(a);
            for (int p = 0; p < axis.paths().size(); p++) {
                KeyPath path = axis.paths().get(p);
                JsonNode value = axis.values().get(p).get(step[a]);
                String problem = path.apply(tree, value);
                if (problem != null) {
                    throw atKey.at(axis.at() + "." + path.text(), "in " + base.named() + ": " + problem);
                }
                settings.set(path.text(), value);
                parameters.add(value.isNumber() ? (Object) value.doubleValue()
                        : value.isTextual() ? value.textValue() : value.toString());
            }
        }
        String json = tree.toPrettyString();
        try {
            Set<Path> programs = new LinkedHashSet<>();
            for (Scenario.RobotSpec robot : new ScenarioLoader().load(base.file(), json).robots()) {
                programs.add(robot.app());
            }
            return new Variant(json, settings, parameters, List.copyOf(programs));
        } catch (ScenarioException e) {
            throw culprit(base, axes, step, e);
        }
    }

    /** A scenario error of a run, at the axis value that caused it if one did, else at the scenario. */
    private SweepException culprit(BaseScenario base, List<Axis> axes, int[] step, ScenarioException e) {
        for (int a = 0; a < axes.size(); a++) {
            Axis axis = axes.get(a);
            for (int p = 0; p < axis.paths().size(); p++) {
                KeyPath path = axis.paths().get(p);
                boolean unknownTopKey = e.keyPath().isEmpty() && e.problem().startsWith("unknown key '"
                        + path.topKey() + "'");
                if (unknownTopKey || path.covers(e.keyPath())) {
                    return atValue.at(axis.at() + "." + path.text() + "[" + step[a] + "]", "in " + base.named() + ", "
                            + axis.values().get(p).get(step[a]) + " is refused: "
                            + (e.keyPath().isEmpty() ? "" : e.keyPath() + ": ") + e.problem());
                }
            }
        }
        return atValue.at("scenarios", "with the settings of a run, " + base.named() + " is refused: "
                + (e.keyPath().isEmpty() ? "" : e.keyPath() + ": ") + e.problem());
    }

    private static String key(String scenario, Variant variant, long seed) {
        ObjectNode key = JsonNodeFactory.instance.objectNode();
        key.put("scenario", scenario);
        key.setAll(variant.settings());
        key.put("seed", seed);
        return key.toString();
    }

    /** Steps the axes like an odometer, the last axis fastest; false when all steps are done. */
    private static boolean next(int[] step, List<Axis> axes) {
        for (int a = axes.size() - 1; a >= 0; a--) {
            if (++step[a] < axes.get(a).size()) {
                return true;
            }
            step[a] = 0;
        }
        return false;
    }
}
