package org.starl.sim.scenario;

import java.nio.file.Files;
import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.platform.Platform;
import org.starl.runtime.platform.PlatformParameters;
import org.starl.runtime.platform.Platforms;
import org.starl.runtime.random.RandomSource;

/**
 * The robots of a scenario: their count against the limit, each entry's platform and
 * parameters, and where each robot starts (a start, or a layout's placements), inside the
 * world, clear of the obstacles and of the robots placed before it; and the program each runs.
 */
final class RobotsResolver {
    static final double DEFAULT_CIRCLE_RADIUS_MM = 1000;

    private final ScenarioKeys keys;

    RobotsResolver(ScenarioKeys keys) {
        this.keys = keys;
    }

    /** Checks each entry's count, and the robots of all entries together, against {@link ScenarioLimits#MAX_ROBOTS}. */
    void countRobots(List<ScenarioFile.Robot> raw) throws ScenarioException {
        long total = 0;
        for (int i = 0; i < raw.size(); i++) {
            Long count = raw.get(i).count();
            String keyPath = "robots[" + i + "]" + (count == null ? "" : ".count");
            if (count != null && (count < 1 || count > ScenarioLimits.MAX_ROBOTS)) {
                throw keys.error(keyPath, "must be a whole number of robots from 1 to "
                        + ScenarioKeys.plain(ScenarioLimits.MAX_ROBOTS) + ", not " + count);
            }
            total += count == null ? 1 : count;
            if (total > ScenarioLimits.MAX_ROBOTS) {
                throw keys.error(keyPath, String.format(Locale.ROOT, "makes %,d robots in all; a scenario has at most %,d",
                        total, ScenarioLimits.MAX_ROBOTS));
            }
        }
    }

    /** The program {@code app} names, relative to the scenario file, which must exist. */
    Path appPath(String app, String keyPath) throws ScenarioException {
        if (app == null || app.isBlank()) {
            throw keys.error(keyPath, "must name a .starl program or a .jar made by starl compile");
        }
        if (!app.endsWith(".starl") && !app.endsWith(".jar")) {
            throw keys.error(keyPath, "'" + app + "' is neither a .starl program nor a .jar");
        }
        Path base = keys.file().toAbsolutePath().getParent();
        Path resolved;
        try {
            resolved = base == null ? Path.of(app) : base.resolve(app).normalize();
        } catch (InvalidPathException e) {
            throw keys.error(keyPath, "not a file name this system can open: " + e.getReason());
        }
        if (!Files.isRegularFile(resolved)) {
            throw keys.error(keyPath, "no such file: " + app + " (looked for " + resolved + ")");
        }
        return resolved;
    }

    /** The robots of the entries {@code raw}, ids in order, each running its own program or {@code defaultApp}. */
    List<Scenario.RobotSpec> robots(List<ScenarioFile.Robot> raw, Scenario.Bounds world, Obstacles obstacles,
                                            Path defaultApp, long seed) throws ScenarioException {
        if (raw.isEmpty()) {
            throw keys.error("robots", "a scenario needs at least one robot");
        }
        List<Platform> platforms = new ArrayList<>();
        List<PlatformParameters> parameters = new ArrayList<>();
        double largestRadiusMm = 0;
        for (int entry = 0; entry < raw.size(); entry++) {
            String keyPath = "robots[" + entry + "]";
            try {
                platforms.add(Platforms.named(raw.get(entry).platform()));
            } catch (IllegalArgumentException e) {
                throw keys.error(keyPath + ".platform", e.getMessage());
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
                    throw keys.error(keyPath + ".start", "the start " + start.format(0) + " lies outside the world");
                }
                if (obstacles.distanceMm(start, params.dims()) <= params.radiusMm()) {
                    throw keys.error(keyPath + ".start", "the robot at " + start.format(0) + " overlaps an obstacle");
                }
                ItemPosition other = taken.closerThan(start, 2 * params.radiusMm());
                if (other != null) {
                    throw keys.error(keyPath, "the robot at " + start.format(0) + " overlaps the robot at "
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
            throw keys.error(keyPath + ".heading", "must be an angle in radians from -4π to 4π, not " + heading
                    + (Math.abs(heading) <= 360 ? " (degrees?)" : ""));
        }
        if (robot.layout() == null) {
            if (count != 1) {
                throw keys.error(keyPath + ".layout", "an entry of " + count + " robots needs a layout: random, grid or circle");
            }
            if (robot.start() == null) {
                throw keys.error(keyPath, "a robot needs a 'start' position, or a 'layout'");
            }
            return List.of(new Layouts.Placement(keys.point(robot.start(), keyPath + ".start", true), heading));
        }
        if (robot.start() != null) {
            throw keys.error(keyPath + ".start", "give either a 'start' or a 'layout', not both");
        }
        try {
            return switch (robot.layout()) {
                case "random" -> Layouts.random(count, radiusMm, world, obstacles, taken, random);
                case "grid" -> Layouts.grid(count, radiusMm, keys.positive(robot.spacingMm(), 4 * radiusMm,
                        keyPath + ".spacingMm", ScenarioLimits.MAX_COORDINATE_MM, "millimetres"), world, obstacles);
                case "circle" -> Layouts.circle(count, radiusMm, keys.positive(robot.radiusMm(), DEFAULT_CIRCLE_RADIUS_MM,
                        keyPath + ".radiusMm", ScenarioLimits.MAX_COORDINATE_MM, "millimetres"), world, obstacles);
                default -> throw keys.error(keyPath + ".layout", "unknown layout '" + robot.layout()
                        + "'; known layouts: random, grid, circle");
            };
        } catch (Layouts.DoesNotFit e) {
            throw keys.error(keyPath + ".layout", e.getMessage());
        }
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
        keys.positive(params.qdMm(), 0, keyPath + ".qdMm", ScenarioLimits.MAX_COORDINATE_MM, "millimetres");
        keys.positive(params.dtS(), 0, keyPath + ".dtS", ScenarioLimits.MAX_TIME_S, "seconds");
        keys.positive(params.radiusMm(), 0, keyPath + ".radiusMm", ScenarioLimits.MAX_COORDINATE_MM, "millimetres");
        try {
            return defaults.withOverrides(params.qdMm(), params.dtS(), params.radiusMm());
        } catch (IllegalArgumentException e) {
            throw keys.error(keyPath, e.getMessage());
        }
    }
}
