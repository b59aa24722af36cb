package org.starl.sim.scenario;

import com.fasterxml.jackson.databind.JsonNode;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.json.JsonLocator;
import org.starl.json.ObstacleJson;
import org.starl.json.StrictJson;

/**
 * The resolution of a scenario read by {@link ScenarioLoader}: applies the defaults and checks
 * what Jackson cannot (ranges, the keys a fault takes, layouts that fit, programs that exist; the
 * obstacles by {@link org.starl.json.ObstacleJson}'s rules for written files), with the location
 * of each key at hand for its {@link ScenarioException} ({@link ScenarioKeys}). It resolves the
 * scenario's own keys and the world, and hands the robots to {@link RobotsResolver} and the
 * network, environment and faults to {@link ConditionsResolver}.
 */
final class ScenarioResolver {
    static final double DEFAULT_UNTIL_S = 60;
    static final List<Double> DEFAULT_WORLD_MIN = List.of(0.0, 0.0, 0.0);
    static final List<Double> DEFAULT_WORLD_MAX = List.of(5000.0, 3000.0, 3000.0);

    /** The obstacles' rules: a scenario's coordinates within its limit. */
    private static final ObstacleJson OBSTACLES = ObstacleJson.written(ScenarioLimits.MAX_COORDINATE_MM);

    private final ScenarioKeys keys;
    private final RobotsResolver robotsResolver;
    private final ConditionsResolver conditions;

    ScenarioResolver(Path file, JsonLocator locations) {
        this.keys = new ScenarioKeys(file, locations);
        this.robotsResolver = new RobotsResolver(keys);
        this.conditions = new ConditionsResolver(keys);
    }

    /** The scenario {@code raw}; {@code obstacleTree} is the tree of its {@code world.obstacles}, null without them. */
    Scenario resolve(ScenarioFile raw, JsonNode obstacleTree) throws ScenarioException {
        keys.require(raw.app(), "", "app");
        keys.require(raw.robots(), "", "robots");
        for (int i = 0; i < raw.robots().size(); i++) {
            keys.require(raw.robots().get(i), "robots[" + i + "]", null);
            keys.require(raw.robots().get(i).platform(), "robots[" + i + "]", "platform");
        }
        if (raw.world() != null && raw.world().obstacles() != null) {
            for (int i = 0; i < raw.world().obstacles().size(); i++) {
                keys.require(raw.world().obstacles().get(i), "world.obstacles[" + i + "]", null);
                keys.require(raw.world().obstacles().get(i).type(), "world.obstacles[" + i + "]", "type");
            }
        }
        if (raw.faults() != null) {
            for (int i = 0; i < raw.faults().size(); i++) {
                keys.require(raw.faults().get(i), "faults[" + i + "]", null);
                keys.require(raw.faults().get(i).at(), "faults[" + i + "]", "at");
                keys.require(raw.faults().get(i).kind(), "faults[" + i + "]", "kind");
            }
        }
        String name = raw.name() != null ? raw.name() : baseName(keys.file());
        long seed = raw.seed() != null ? raw.seed() : 0;
        double until = raw.until() != null ? raw.until() : DEFAULT_UNTIL_S;
        if (!(until > 0 && until <= ScenarioLimits.MAX_TIME_S)) {
            throw keys.error("until", "must be a positive number of seconds, at most " + ScenarioKeys.plain(ScenarioLimits.MAX_TIME_S)
                    + ", not " + until);
        }
        // Every count is known before any robot is placed: a huge one is refused before it is built.
        robotsResolver.countRobots(raw.robots());
        Scenario.Bounds world = bounds(raw.world());
        Obstacles obstacles = obstacles(obstacleTree);
        List<ItemPosition> waypoints = new ArrayList<>();
        if (raw.inputs() != null && raw.inputs().waypoints() != null) {
            List<List<Double>> points = raw.inputs().waypoints();
            for (int i = 0; i < points.size(); i++) {
                waypoints.add(keys.point(points.get(i), "inputs.waypoints[" + i + "]", true));
            }
        }
        Path app = robotsResolver.appPath(raw.app(), "app");
        List<Scenario.RobotSpec> robots = robotsResolver.robots(raw.robots(), world, obstacles, app, seed);
        Scenario.NetworkSpec network = conditions.network(raw.network());
        Scenario.EnvironmentSpec environment = conditions.environment(raw.environment());
        List<Scenario.FaultSpec> faults = conditions.faults(raw.faults(), robots.size());
        Scenario.StopWhen stopWhen = stopWhen(raw.stopWhen());
        List<String> record = record(raw.record());
        boolean robotContact = raw.world() == null || raw.world().robotContact() == null || raw.world().robotContact();
        boolean robotAvoidance = raw.world() == null || raw.world().robotAvoidance() == null
                || raw.world().robotAvoidance();
        return new Scenario(name, keys.file(), seed, until, world, obstacles, robotContact, robotAvoidance, waypoints,
                robots, network, environment, faults, stopWhen, record);
    }

    /** The program variables to record: names as StarL writes them, each once (whether the program has them is the run's to say). */
    private List<String> record(List<String> names) throws ScenarioException {
        if (names == null) {
            return List.of();
        }
        Set<String> seen = new HashSet<>();
        for (int i = 0; i < names.size(); i++) {
            String name = names.get(i);
            if (name == null || !name.matches("[A-Za-z_][A-Za-z0-9_]*")) {
                throw keys.error("record[" + i + "]", "must be the name of a program variable (a letter or _, then "
                        + "letters, digits and _), not " + StrictJson.quote(name));
            }
            if (!seen.add(name)) {
                throw keys.error("record[" + i + "]", "'" + name + "' is named twice");
            }
        }
        return List.copyOf(names);
    }

    private static String baseName(Path file) {
        String name = file.getFileName().toString();
        return name.endsWith(".json") ? name.substring(0, name.length() - 5) : name;
    }

    private Scenario.Bounds bounds(ScenarioFile.World raw) throws ScenarioException {
        List<Double> min = raw != null && raw.min() != null ? raw.min() : DEFAULT_WORLD_MIN;
        List<Double> max = raw != null && raw.max() != null ? raw.max() : DEFAULT_WORLD_MAX;
        ItemPosition lo = keys.point(min, "world.min", false);
        ItemPosition hi = keys.point(max, "world.max", false);
        if (lo.x() >= hi.x() || lo.y() >= hi.y() || lo.z() > hi.z()) {
            throw keys.error("world.max", "must exceed world.min in x and y (and not be below it in z): min "
                    + lo.format(0) + ", max " + hi.format(0));
        }
        return new Scenario.Bounds(lo, hi);
    }

    private Obstacles obstacles(JsonNode tree) throws ScenarioException {
        return tree == null ? Obstacles.NONE : OBSTACLES.list(tree, "world.obstacles", keys::error);
    }

    private Scenario.StopWhen stopWhen(String raw) throws ScenarioException {
        if (raw == null || raw.equals("time")) {
            return Scenario.StopWhen.TIME;
        }
        if (raw.equals("allDone")) {
            return Scenario.StopWhen.ALL_DONE;
        }
        throw keys.error("stopWhen", "unknown stop condition '" + raw + "'; known: allDone, time");
    }
}
