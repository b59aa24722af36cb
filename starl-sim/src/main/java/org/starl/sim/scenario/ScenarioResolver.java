package org.starl.sim.scenario;

import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.databind.JsonNode;
import java.nio.file.Files;
import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.platform.Platform;
import org.starl.runtime.platform.PlatformParameters;
import org.starl.runtime.platform.Platforms;
import org.starl.runtime.random.RandomSource;
import org.starl.json.JsonLocator;
import org.starl.json.ObstacleJson;
import org.starl.json.StrictJson;

/**
 * The resolution of a scenario read by {@link ScenarioLoader}: applies the defaults and checks
 * what Jackson cannot (ranges, the keys a fault takes, layouts that fit, programs that exist; the
 * obstacles by {@link org.starl.json.ObstacleJson}'s rules for written files), with the location
 * of each key at hand for its {@link ScenarioException}.
 */
final class ScenarioResolver {
    static final double DEFAULT_UNTIL_S = 60;
    static final List<Double> DEFAULT_WORLD_MIN = List.of(0.0, 0.0, 0.0);
    static final List<Double> DEFAULT_WORLD_MAX = List.of(5000.0, 3000.0, 3000.0);
    static final double DEFAULT_DELAY_MS = 15;
    static final double DEFAULT_JITTER_MS = 5;
    static final double DEFAULT_CIRCLE_RADIUS_MM = 1000;

    /** The obstacles' rules: a scenario's coordinates within its limit. */
    private static final ObstacleJson OBSTACLES = ObstacleJson.written(ScenarioLimits.MAX_COORDINATE_MM);

    private final Path file;
    private final JsonLocator locations;

    ScenarioResolver(Path file, JsonLocator locations) {
        this.file = file;
        this.locations = locations;
    }

    private ScenarioException error(String keyPath, String message) {
        JsonLocation at = locations.find(keyPath);
        return new ScenarioException(file, at == null ? 0 : at.getLineNr(), at == null ? 0 : at.getColumnNr(), keyPath,
                message);
    }

    /** The scenario {@code raw}; {@code obstacleTree} is the tree of its {@code world.obstacles}, null without them. */
    Scenario resolve(ScenarioFile raw, JsonNode obstacleTree) throws ScenarioException {
        require(raw.app(), "", "app");
        require(raw.robots(), "", "robots");
        for (int i = 0; i < raw.robots().size(); i++) {
            require(raw.robots().get(i), "robots[" + i + "]", null);
            require(raw.robots().get(i).platform(), "robots[" + i + "]", "platform");
        }
        if (raw.world() != null && raw.world().obstacles() != null) {
            for (int i = 0; i < raw.world().obstacles().size(); i++) {
                require(raw.world().obstacles().get(i), "world.obstacles[" + i + "]", null);
                require(raw.world().obstacles().get(i).type(), "world.obstacles[" + i + "]", "type");
            }
        }
        if (raw.faults() != null) {
            for (int i = 0; i < raw.faults().size(); i++) {
                require(raw.faults().get(i), "faults[" + i + "]", null);
                require(raw.faults().get(i).at(), "faults[" + i + "]", "at");
                require(raw.faults().get(i).kind(), "faults[" + i + "]", "kind");
            }
        }
        String name = raw.name() != null ? raw.name() : baseName(file);
        long seed = raw.seed() != null ? raw.seed() : 0;
        double until = raw.until() != null ? raw.until() : DEFAULT_UNTIL_S;
        if (!(until > 0 && until <= ScenarioLimits.MAX_TIME_S)) {
            throw error("until", "must be a positive number of seconds, at most " + plain(ScenarioLimits.MAX_TIME_S)
                    + ", not " + until);
        }
        // Every count is known before any robot is placed: a huge one is refused before it is built.
        countRobots(raw.robots());
        Scenario.Bounds world = bounds(raw.world());
        Obstacles obstacles = obstacles(obstacleTree);
        List<ItemPosition> waypoints = new ArrayList<>();
        if (raw.inputs() != null && raw.inputs().waypoints() != null) {
            List<List<Double>> points = raw.inputs().waypoints();
            for (int i = 0; i < points.size(); i++) {
                waypoints.add(point(points.get(i), "inputs.waypoints[" + i + "]", true));
            }
        }
        Path app = appPath(raw.app(), "app");
        List<Scenario.RobotSpec> robots = robots(raw.robots(), world, obstacles, app, seed);
        Scenario.NetworkSpec network = network(raw.network());
        Scenario.EnvironmentSpec environment = environment(raw.environment());
        List<Scenario.FaultSpec> faults = faults(raw.faults(), robots.size());
        Scenario.StopWhen stopWhen = stopWhen(raw.stopWhen());
        List<String> record = record(raw.record());
        boolean robotContact = raw.world() == null || raw.world().robotContact() == null || raw.world().robotContact();
        boolean robotAvoidance = raw.world() == null || raw.world().robotAvoidance() == null
                || raw.world().robotAvoidance();
        return new Scenario(name, file, seed, until, world, obstacles, robotContact, robotAvoidance, waypoints,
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
                throw error("record[" + i + "]", "must be the name of a program variable (a letter or _, then "
                        + "letters, digits and _), not " + StrictJson.quote(name));
            }
            if (!seen.add(name)) {
                throw error("record[" + i + "]", "'" + name + "' is named twice");
            }
        }
        return List.copyOf(names);
    }

    /** Checks each entry's count, and the robots of all entries together, against {@link ScenarioLimits#MAX_ROBOTS}. */
    private void countRobots(List<ScenarioFile.Robot> raw) throws ScenarioException {
        long total = 0;
        for (int i = 0; i < raw.size(); i++) {
            Long count = raw.get(i).count();
            String keyPath = "robots[" + i + "]" + (count == null ? "" : ".count");
            if (count != null && (count < 1 || count > ScenarioLimits.MAX_ROBOTS)) {
                throw error(keyPath, "must be a whole number of robots from 1 to "
                        + plain(ScenarioLimits.MAX_ROBOTS) + ", not " + count);
            }
            total += count == null ? 1 : count;
            if (total > ScenarioLimits.MAX_ROBOTS) {
                throw error(keyPath, String.format(Locale.ROOT, "makes %,d robots in all; a scenario has at most %,d",
                        total, ScenarioLimits.MAX_ROBOTS));
            }
        }
    }

    /**
     * {@code value}, or {@code fallback} if absent; a value outside {@code [min, max]} is an error
     * that says the range, e.g. "must be a number of milliseconds from 0 to 3,600,000, not -5.0".
     */
    private double within(Double value, double fallback, String keyPath, double min, double max, String unit)
            throws ScenarioException {
        if (value == null) {
            return fallback;
        }
        if (!(value >= min && value <= max)) {
            throw error(keyPath, "must be a number of " + unit + " from " + plain(min) + " to " + plain(max)
                    + ", not " + value);
        }
        return value;
    }

    /** As {@link #within}, for a quantity that must be more than 0. */
    private double positive(Double value, double fallback, String keyPath, double max, String unit)
            throws ScenarioException {
        if (value != null && !(value > 0 && value <= max)) {
            throw error(keyPath, "must be a positive number of " + unit + ", at most " + plain(max) + ", not "
                    + value);
        }
        return value == null ? fallback : value;
    }

    /** A limit as people write it: 3,600,000, or 6.283. */
    private static String plain(double value) {
        if (value == Math.rint(value) && Math.abs(value) < 1e15) {
            return String.format(Locale.ROOT, "%,d", (long) value);
        }
        return String.format(Locale.ROOT, "%.3f", value);
    }

    /** A key that must be present: reported on the object that lacks it. */
    private void require(Object value, String objectPath, String key) throws ScenarioException {
        if (value == null) {
            throw error(objectPath, key == null ? "must be an object, not null" : "missing key '" + key + "'");
        }
    }

    private static String baseName(Path file) {
        String name = file.getFileName().toString();
        return name.endsWith(".json") ? name.substring(0, name.length() - 5) : name;
    }

    private Path appPath(String app, String keyPath) throws ScenarioException {
        if (app == null || app.isBlank()) {
            throw error(keyPath, "must name a .starl program or a .jar made by starl compile");
        }
        if (!app.endsWith(".starl") && !app.endsWith(".jar")) {
            throw error(keyPath, "'" + app + "' is neither a .starl program nor a .jar");
        }
        Path base = file.toAbsolutePath().getParent();
        Path resolved;
        try {
            resolved = base == null ? Path.of(app) : base.resolve(app).normalize();
        } catch (InvalidPathException e) {
            throw error(keyPath, "not a file name this system can open: " + e.getReason());
        }
        if (!Files.isRegularFile(resolved)) {
            throw error(keyPath, "no such file: " + app + " (looked for " + resolved + ")");
        }
        return resolved;
    }

    private Scenario.Bounds bounds(ScenarioFile.World raw) throws ScenarioException {
        List<Double> min = raw != null && raw.min() != null ? raw.min() : DEFAULT_WORLD_MIN;
        List<Double> max = raw != null && raw.max() != null ? raw.max() : DEFAULT_WORLD_MAX;
        ItemPosition lo = point(min, "world.min", false);
        ItemPosition hi = point(max, "world.max", false);
        if (lo.x() >= hi.x() || lo.y() >= hi.y() || lo.z() > hi.z()) {
            throw error("world.max", "must exceed world.min in x and y (and not be below it in z): min "
                    + lo.format(0) + ", max " + hi.format(0));
        }
        return new Scenario.Bounds(lo, hi);
    }

    private Obstacles obstacles(JsonNode tree) throws ScenarioException {
        return tree == null ? Obstacles.NONE : OBSTACLES.list(tree, "world.obstacles", this::error);
    }

    /** [x, y, z], or [x, y] (z = 0) where {@code planarAllowed}. */
    private ItemPosition point(List<Double> xyz, String keyPath, boolean planarAllowed) throws ScenarioException {
        if (xyz == null || containsNull(xyz) || xyz.size() > 3 || xyz.size() < (planarAllowed ? 2 : 3)) {
            throw error(keyPath, planarAllowed ? "a point is [x, y] or [x, y, z] in millimetres"
                    : "a point is [x, y, z] in millimetres");
        }
        for (int i = 0; i < xyz.size(); i++) {
            coordinate(xyz.get(i), keyPath + "[" + i + "]");
        }
        return new ItemPosition(xyz.get(0), xyz.get(1), xyz.size() == 3 ? xyz.get(2) : 0);
    }

    /** A coordinate: within ±{@link ScenarioLimits#MAX_COORDINATE_MM}. */
    private double coordinate(Double value, String keyPath) throws ScenarioException {
        double max = ScenarioLimits.MAX_COORDINATE_MM;
        if (!(value >= -max && value <= max)) {
            throw error(keyPath, "a coordinate must be a number of millimetres from " + plain(-max) + " to "
                    + plain(max) + ", not " + value);
        }
        return value;
    }

    private List<Scenario.RobotSpec> robots(List<ScenarioFile.Robot> raw, Scenario.Bounds world, Obstacles obstacles,
                                            Path defaultApp, long seed) throws ScenarioException {
        if (raw.isEmpty()) {
            throw error("robots", "a scenario needs at least one robot");
        }
        List<Platform> platforms = new ArrayList<>();
        List<PlatformParameters> parameters = new ArrayList<>();
        double largestRadiusMm = 0;
        for (int entry = 0; entry < raw.size(); entry++) {
            String keyPath = "robots[" + entry + "]";
            try {
                platforms.add(Platforms.named(raw.get(entry).platform()));
            } catch (IllegalArgumentException e) {
                throw error(keyPath + ".platform", e.getMessage());
            }
            parameters.add(parameters(platforms.get(entry), raw.get(entry).params(), keyPath + ".params"));
            largestRadiusMm = Math.max(largestRadiusMm, parameters.get(entry).radiusMm());
        }
        // Random layouts draw from a stream of their own, so robots' runs do not depend on it.
        RandomSource layoutRandom = RandomSource.seeded(seed ^ 0x4c41594f5554L);
        List<Scenario.RobotSpec> robots = new ArrayList<>();
        // Cells as wide as the farthest any placement looks (3 radii), so each look is at 9 cells.
        Occupancy taken = new Occupancy(3 * largestRadiusMm);
        for (int entry = 0; entry < raw.size(); entry++) {
            ScenarioFile.Robot robot = raw.get(entry);
            String keyPath = "robots[" + entry + "]";
            Platform platform = platforms.get(entry);
            PlatformParameters params = parameters.get(entry);
            Path app = robot.app() != null ? appPath(robot.app(), keyPath + ".app") : defaultApp;
            for (Layouts.Placement placement : placements(robot, keyPath, params.radiusMm(), world, obstacles,
                    taken, layoutRandom)) {
                ItemPosition start = placement.position();
                if (!inside(start, world)) {
                    throw error(keyPath + ".start", "the start " + start.format(0) + " lies outside the world");
                }
                if (obstacles.distanceMm(start, params.dims()) <= params.radiusMm()) {
                    throw error(keyPath + ".start", "the robot at " + start.format(0) + " overlaps an obstacle");
                }
                ItemPosition other = taken.closerThan(start, 2 * params.radiusMm());
                if (other != null) {
                    throw error(keyPath, "the robot at " + start.format(0) + " overlaps the robot at "
                            + other.format(0));
                }
                taken.add(start);
                robots.add(new Scenario.RobotSpec(robots.size(), platform, params,
                        new Pose(start, placement.headingRad()), app));
            }
        }
        return robots;
    }

    private List<Layouts.Placement> placements(ScenarioFile.Robot robot, String keyPath, double radiusMm,
                                               Scenario.Bounds world, Obstacles obstacles, Occupancy taken,
                                               RandomSource random) throws ScenarioException {
        // countRobots has checked the count.
        int count = robot.count() != null ? robot.count().intValue() : 1;
        double heading = robot.heading() != null ? robot.heading() : 0;
        // Two turns either way: room for an angle computed as another plus a turn; 90 is degrees.
        if (!(Math.abs(heading) <= 4 * Math.PI)) {
            throw error(keyPath + ".heading", "must be an angle in radians from -4π to 4π, not " + heading
                    + (Math.abs(heading) <= 360 ? " (degrees?)" : ""));
        }
        if (robot.layout() == null) {
            if (count != 1) {
                throw error(keyPath + ".layout", "an entry of " + count + " robots needs a layout: random, grid or circle");
            }
            if (robot.start() == null) {
                throw error(keyPath, "a robot needs a 'start' position, or a 'layout'");
            }
            return List.of(new Layouts.Placement(point(robot.start(), keyPath + ".start", true), heading));
        }
        if (robot.start() != null) {
            throw error(keyPath + ".start", "give either a 'start' or a 'layout', not both");
        }
        try {
            return switch (robot.layout()) {
                case "random" -> Layouts.random(count, radiusMm, world, obstacles, taken, random);
                case "grid" -> Layouts.grid(count, radiusMm, positive(robot.spacingMm(), 4 * radiusMm,
                        keyPath + ".spacingMm", ScenarioLimits.MAX_COORDINATE_MM, "millimetres"), world, obstacles);
                case "circle" -> Layouts.circle(count, radiusMm, positive(robot.radiusMm(), DEFAULT_CIRCLE_RADIUS_MM,
                        keyPath + ".radiusMm", ScenarioLimits.MAX_COORDINATE_MM, "millimetres"), world, obstacles);
                default -> throw error(keyPath + ".layout", "unknown layout '" + robot.layout()
                        + "'; known layouts: random, grid, circle");
            };
        } catch (Layouts.DoesNotFit e) {
            throw error(keyPath + ".layout", e.getMessage());
        }
    }

    private static boolean containsNull(List<?> values) {
        for (Object value : values) {
            if (value == null) {
                return true;
            }
        }
        return false;
    }

    private static boolean inside(ItemPosition p, Scenario.Bounds world) {
        return p.x() >= world.min().x() && p.x() <= world.max().x() && p.y() >= world.min().y()
                && p.y() <= world.max().y() && p.z() >= world.min().z() && p.z() <= world.max().z();
    }

    private PlatformParameters parameters(Platform platform, ScenarioFile.Params params, String keyPath)
            throws ScenarioException {
        PlatformParameters defaults = platform.defaults();
        if (params == null) {
            return defaults;
        }
        positive(params.qdMm(), 0, keyPath + ".qdMm", ScenarioLimits.MAX_COORDINATE_MM, "millimetres");
        positive(params.dtS(), 0, keyPath + ".dtS", ScenarioLimits.MAX_TIME_S, "seconds");
        positive(params.radiusMm(), 0, keyPath + ".radiusMm", ScenarioLimits.MAX_COORDINATE_MM, "millimetres");
        try {
            return defaults.withOverrides(params.qdMm(), params.dtS(), params.radiusMm());
        } catch (IllegalArgumentException e) {
            throw error(keyPath, e.getMessage());
        }
    }

    private Scenario.NetworkSpec network(ScenarioFile.Network raw) throws ScenarioException {
        double delay = within(raw == null ? null : raw.delayMs(), DEFAULT_DELAY_MS, "network.delayMs", 0,
                ScenarioLimits.MAX_DELAY_MS, "milliseconds");
        double jitter = raw != null && raw.jitterMs() != null ? raw.jitterMs() : DEFAULT_JITTER_MS;
        double loss = raw != null && raw.loss() != null ? raw.loss() : 0;
        double duplicate = raw != null && raw.duplicate() != null ? raw.duplicate() : 0;
        Double range = raw != null ? raw.rangeMm() : null;
        if (!(jitter >= 0 && jitter <= delay)) {
            throw error("network.jitterMs", "must lie between 0 and delayMs (" + delay + "), not " + jitter);
        }
        probability(loss, "network.loss");
        probability(duplicate, "network.duplicate");
        if (range != null && !(range > 0 && range <= ScenarioLimits.MAX_COORDINATE_MM)) {
            throw error("network.rangeMm", "must be a positive distance in millimetres, at most "
                    + plain(ScenarioLimits.MAX_COORDINATE_MM) + ", or null for no limit; not " + range);
        }
        return new Scenario.NetworkSpec(delay, jitter, loss, duplicate, range);
    }

    private void probability(double p, String keyPath) throws ScenarioException {
        if (!(p >= 0 && p <= 1)) {
            throw error(keyPath, "must be a probability between 0 and 1, not " + p);
        }
    }

    private Scenario.EnvironmentSpec environment(ScenarioFile.Environment raw) throws ScenarioException {
        if (raw != null && raw.windMps() != null && raw.windMps() < 0) {
            throw error("environment.windMps", "must not be negative (set windDirectionDeg for the direction)");
        }
        double wind = within(raw == null ? null : raw.windMps(), 0, "environment.windMps", 0,
                ScenarioLimits.MAX_WIND_MPS, "metres per second");
        double gust = within(raw == null ? null : raw.gustMps(), 0, "environment.gustMps", 0,
                ScenarioLimits.MAX_WIND_MPS, "metres per second");
        double direction = within(raw == null ? null : raw.windDirectionDeg(), 0, "environment.windDirectionDeg",
                -360, 360, "degrees");
        double noise = within(raw == null ? null : raw.positionNoiseMm(), 0, "environment.positionNoiseMm", 0,
                ScenarioLimits.MAX_POSITION_NOISE_MM, "millimetres");
        Double sensing = raw == null ? null : raw.sensingRangeMm();
        if (sensing != null && !(sensing > 0 && sensing <= ScenarioLimits.MAX_COORDINATE_MM)) {
            throw error("environment.sensingRangeMm", "must be a positive number of millimetres, at most "
                    + plain(ScenarioLimits.MAX_COORDINATE_MM) + ", not " + sensing + " (leave it out for no limit)");
        }
        return new Scenario.EnvironmentSpec(wind, gust, Math.toRadians(direction), noise, sensing);
    }

    private List<Scenario.FaultSpec> faults(List<ScenarioFile.Fault> raw, int robots) throws ScenarioException {
        List<Scenario.FaultSpec> faults = new ArrayList<>();
        if (raw == null) {
            return faults;
        }
        for (int i = 0; i < raw.size(); i++) {
            ScenarioFile.Fault fault = raw.get(i);
            String keyPath = "faults[" + i + "]";
            within(fault.at(), 0, keyPath + ".at", 0, ScenarioLimits.MAX_TIME_S, "seconds");
            switch (fault.kind()) {
                case "crash" -> {
                    if (fault.robot() == null) {
                        throw error(keyPath, "a crash names its 'robot'");
                    }
                    if (fault.robot() < 0 || fault.robot() >= robots) {
                        throw error(keyPath + ".robot", "there is no robot " + fault.robot() + "; robots are 0.."
                                + (robots - 1));
                    }
                    if (fault.groups() != null || fault.until() != null) {
                        throw error(keyPath, "a crash is for good: it has 'at' and 'robot' only");
                    }
                    faults.add(new Scenario.Crash(fault.at(), fault.robot()));
                }
                case "partition" -> faults.add(partition(fault, keyPath, robots));
                default -> throw error(keyPath + ".kind", "unknown fault '" + fault.kind()
                        + "'; known faults: crash, partition");
            }
        }
        return faults;
    }

    private Scenario.Partition partition(ScenarioFile.Fault fault, String keyPath, int robots)
            throws ScenarioException {
        if (fault.until() == null || fault.until() <= fault.at()) {
            throw error(keyPath + ".until", "a partition needs an 'until' later than its 'at'");
        }
        within(fault.until(), 0, keyPath + ".until", 0, ScenarioLimits.MAX_TIME_S, "seconds");
        if (fault.groups() == null || fault.groups().size() < 2) {
            throw error(keyPath + ".groups", "a partition needs at least two groups of robot ids");
        }
        if (fault.robot() != null) {
            throw error(keyPath + ".robot", "a partition has 'groups', not 'robot'");
        }
        boolean[] seen = new boolean[robots];
        for (int g = 0; g < fault.groups().size(); g++) {
            if (fault.groups().get(g) == null) {
                throw error(keyPath + ".groups[" + g + "]", "a group is a list of robot ids, not null");
            }
            for (Integer id : fault.groups().get(g)) {
                String at = keyPath + ".groups[" + g + "]";
                if (id == null || id < 0 || id >= robots) {
                    throw error(at, "there is no robot " + id + "; robots are 0.." + (robots - 1));
                }
                if (seen[id]) {
                    throw error(at, "robot " + id + " is in two groups");
                }
                seen[id] = true;
            }
        }
        return new Scenario.Partition(fault.at(), fault.until(), fault.groups());
    }

    private Scenario.StopWhen stopWhen(String raw) throws ScenarioException {
        if (raw == null || raw.equals("time")) {
            return Scenario.StopWhen.TIME;
        }
        if (raw.equals("allDone")) {
            return Scenario.StopWhen.ALL_DONE;
        }
        throw error("stopWhen", "unknown stop condition '" + raw + "'; known: allDone, time");
    }
}
