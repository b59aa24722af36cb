package org.starl.sim.scenario;

import java.util.Map;
import org.starl.json.JsonReadLimits;
import org.starl.json.ObstacleJson;

/**
 * The sizes and ranges a scenario may have (docs/simulator.md, "Limits"). Sizes are checked
 * before anything of that size is built: the file's size before it is read, the JSON's
 * structure while it is read, the number of robots from the counts before any is placed.
 */
public final class ScenarioLimits {
    /** The largest scenario file, bytes (16 MiB). */
    public static final long MAX_FILE_BYTES = 16L * 1024 * 1024;
    /** How deep arrays and objects may nest (a scenario needs 6). */
    public static final int MAX_NESTING_DEPTH = 32;
    /** The longest string, characters (1 MiB). */
    public static final int MAX_STRING_CHARS = 1024 * 1024;
    /** The longest key, characters. */
    public static final int MAX_KEY_CHARS = 1_000;
    /** The longest number as written, characters. */
    public static final int MAX_NUMBER_CHARS = 100;
    /** The most values (numbers, strings, booleans, nulls, arrays and objects) in one file. */
    public static final int MAX_VALUES = 1_000_000;
    /** The most robots in a scenario, all entries and counts together. */
    public static final int MAX_ROBOTS = 10_000;
    /** The most way-points in {@code inputs.waypoints}. */
    public static final int MAX_WAYPOINTS = 10_000;
    /** The most obstacles in {@code world.obstacles}. */
    public static final int MAX_OBSTACLES = 1_000;
    /** The most corners of one polygon. */
    public static final int MAX_POLYGON_POINTS = 1_000;
    /** The most scripted faults. */
    public static final int MAX_FAULTS = 10_000;
    /** The most values of any other array. */
    public static final int MAX_OTHER_ARRAY = 10_000;
    /** The largest coordinate, either way, millimetres (1,000 km); also the largest distance or radius. */
    public static final double MAX_COORDINATE_MM = ObstacleJson.WRITTEN_MAX_COORDINATE_MM;
    /** The longest time, seconds (about 116 days): {@code until}, fault times, a robot's dwell time. */
    public static final double MAX_TIME_S = 1e7;
    /** The longest radio delay, milliseconds (an hour). */
    public static final double MAX_DELAY_MS = 3_600_000;
    /** The strongest mean wind and gusts, metres per second. */
    public static final double MAX_WIND_MPS = 50;
    /** The largest position noise, millimetres (10 m). */
    public static final double MAX_POSITION_NOISE_MM = 10_000;

    /** The limits the JSON reader enforces; its count of tokens only backs up that of values (a value has at most 3). */
    static final JsonReadLimits READ_LIMITS = new JsonReadLimits(MAX_NESTING_DEPTH, MAX_STRING_CHARS,
            MAX_NUMBER_CHARS, MAX_KEY_CHARS, 4L * MAX_VALUES);

    /** The arrays with limits of their own, by path with indices as {@code []}, and what they hold. */
    private static final Map<String, Cap> CAPS = Map.of(
            "robots", new Cap(MAX_ROBOTS, "robot entries"),
            "inputs.waypoints", new Cap(MAX_WAYPOINTS, "way-points"),
            "world.obstacles", new Cap(MAX_OBSTACLES, "obstacles"),
            "world.obstacles[].points", new Cap(MAX_POLYGON_POINTS, "corners of a polygon"),
            "faults", new Cap(MAX_FAULTS, "faults"),
            "faults[].groups", new Cap(MAX_ROBOTS, "groups"),
            "faults[].groups[]", new Cap(MAX_ROBOTS, "robots in a group"));
    private static final Cap OTHER = new Cap(MAX_OTHER_ARRAY, "values in an array");
    /** The smallest cap: an array shorter than this is within every limit. */
    static final int SMALLEST_CAP = MAX_OBSTACLES;

    private ScenarioLimits() {
    }

    /** The limit of an array: how many elements it may have and what they are, for the message. */
    record Cap(int max, String what) {
    }

    /** The cap of the array at {@code pattern} (its path with indices as {@code []}). */
    static Cap capOf(String pattern) {
        return CAPS.getOrDefault(pattern, OTHER);
    }
}
