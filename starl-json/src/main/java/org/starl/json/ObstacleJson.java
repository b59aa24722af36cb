package org.starl.json;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.starl.runtime.geom.BoxObstacle;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacle;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.PlanarPoint;
import org.starl.runtime.geom.PrismObstacle;
import org.starl.runtime.geom.RoundObstacle;
import org.starl.runtime.util.Lists;

/**
 * The one reader of obstacle objects, from JSON trees: a {@code box} ({@code min}, {@code max}),
 * a {@code polygon} prism ({@code points}, {@code zmin}, {@code zmax}; absent or null for an
 * unbounded end), a {@code ball} or a {@code column} ({@code center}, {@code radiusMm}), as
 * scenarios, robot configs and traces spell them (docs/reference/scenario.md#obstacles). It reads
 * trees, not bound records, so that it runs wherever Jackson's tree model does (Android among
 * them); writing stays with the runtime's {@code TraceWriter}.
 *
 * <p>Two sets of rules share the types, their keys and the obstacles built: {@link #TRACE} for
 * what {@code TraceWriter} wrote (every key present, {@code null} for an unbounded end, the
 * geometry's own checks), and {@link #written(double)} for files people write, which are checked
 * further: coordinates within the limit, a box's {@code max} not below its {@code min}, the keys
 * of one type only, and messages that say what a shape needs. Every error goes to the caller's
 * {@link Errors} with the key path of the field, so each reader reports it in its own exception
 * with its own location.
 */
public final class ObstacleJson {
    /** The obstacle types, in the order messages list them. */
    public static final List<String> TYPES = Lists.of("box", "polygon", "ball", "column");

    /** The largest coordinate, either way, of a file people write, millimetres (1,000 km): scenarios' and robot configs'. */
    public static final double WRITTEN_MAX_COORDINATE_MM = 1e9;

    /** The rules of traces, as the runtime's {@code TraceWriter} writes them. */
    public static final ObstacleJson TRACE = new ObstacleJson(false, Double.POSITIVE_INFINITY);

    /** Which obstacle types take each obstacle key, in the order they are checked, for the message that refuses it elsewhere. */
    private static final Map<String, String> KEY_OWNERS = new LinkedHashMap<>();

    static {
        KEY_OWNERS.put("min", "boxes");
        KEY_OWNERS.put("max", "boxes");
        KEY_OWNERS.put("points", "polygons");
        KEY_OWNERS.put("zmin", "polygons");
        KEY_OWNERS.put("zmax", "polygons");
        KEY_OWNERS.put("center", "balls and columns");
        KEY_OWNERS.put("radiusMm", "balls and columns");
    }

    /** How the caller refuses a field. */
    @FunctionalInterface
    public interface Errors<E extends Exception> {
        /** The error at {@code keyPath} (as {@code a.b[2].c}; the object's own path for the object). */
        E at(String keyPath, String message);
    }

    private final boolean written;
    private final double maxCoordinateMm;

    private ObstacleJson(boolean written, double maxCoordinateMm) {
        this.written = written;
        this.maxCoordinateMm = maxCoordinateMm;
    }

    /** The rules of files people write (scenarios, robot configs): every coordinate within ±{@code maxCoordinateMm}. */
    public static ObstacleJson written(double maxCoordinateMm) {
        return new ObstacleJson(true, maxCoordinateMm);
    }

    /** The obstacles of the array {@code list}, which is at {@code keyPath}. */
    public <E extends Exception> Obstacles list(JsonNode list, String keyPath, Errors<E> errors) throws E {
        if (!list.isArray()) {
            throw errors.at(keyPath, "must be an array");
        }
        List<Obstacle> obstacles = new ArrayList<>();
        for (int i = 0; i < list.size(); i++) {
            obstacles.add(obstacle(list.get(i), keyPath + "[" + i + "]", errors));
        }
        return new Obstacles(obstacles);
    }

    /** The obstacle {@code node}, which is at {@code keyPath}. */
    public <E extends Exception> Obstacle obstacle(JsonNode node, String keyPath, Errors<E> errors) throws E {
        if (!node.isObject()) {
            throw errors.at(keyPath, written && node.isNull() ? "must be an object, not null" : "must be an object");
        }
        String type = text(node, "type", keyPath, errors);
        try {
            return written ? writtenObstacle(node, type, keyPath, errors) : traceObstacle(node, type, keyPath, errors);
        } catch (IllegalArgumentException e) {
            throw errors.at(keyPath, "a malformed " + type + ": " + e.getMessage());
        }
    }

    private <E extends Exception> Obstacle traceObstacle(JsonNode node, String type, String keyPath, Errors<E> errors)
            throws E {
        return switch (type) {
            case "box" -> new BoxObstacle(triple(node, "min", keyPath, errors), triple(node, "max", keyPath, errors));
            case "polygon" -> {
                JsonNode points = field(node, "points", keyPath, errors);
                if (!points.isArray()) {
                    throw errors.at(keyPath + ".points", "must be an array");
                }
                List<PlanarPoint> corners = new ArrayList<>();
                for (int c = 0; c < points.size(); c++) {
                    JsonNode xy = points.get(c);
                    if (!xy.isArray() || xy.size() != 2 || !xy.get(0).isNumber() || !xy.get(1).isNumber()) {
                        throw errors.at(keyPath + ".points[" + c + "]", "a polygon point is [x, y]");
                    }
                    corners.add(new PlanarPoint(xy.get(0).asDouble(), xy.get(1).asDouble()));
                }
                // An unbounded prism's zmin and zmax are written as null.
                yield new PrismObstacle(corners, bound(node, "zmin", keyPath, Double.NEGATIVE_INFINITY, errors),
                        bound(node, "zmax", keyPath, Double.POSITIVE_INFINITY, errors));
            }
            case "ball", "column" -> new RoundObstacle(triple(node, "center", keyPath, errors),
                    number(node, "radiusMm", keyPath, errors), type.equals("column"));
            default -> throw errors.at(keyPath + ".type", "unknown obstacle type '" + type + "'");
        };
    }

    private <E extends Exception> Obstacle writtenObstacle(JsonNode node, String type, String keyPath, Errors<E> errors)
            throws E {
        switch (type) {
            case "box" -> {
                onlyKeys(node, keyPath, "a box", "'min' and 'max'", errors, "min", "max");
                if (!node.hasNonNull("min") || !node.hasNonNull("max")) {
                    throw errors.at(keyPath, "a box needs 'min' and 'max'");
                }
                ItemPosition min = point(node.get("min"), keyPath + ".min", errors);
                ItemPosition max = point(node.get("max"), keyPath + ".max", errors);
                if (min.x() > max.x() || min.y() > max.y() || min.z() > max.z()) {
                    throw errors.at(keyPath + ".max", "must not be below 'min' in any coordinate");
                }
                return new BoxObstacle(min, max);
            }
            case "polygon" -> {
                onlyKeys(node, keyPath, "a polygon", "'points', 'zmin' and 'zmax'", errors, "points", "zmin", "zmax");
                JsonNode points = node.path("points");
                if (!points.isArray() || points.size() < 3) {
                    throw errors.at(keyPath + ".points", "a polygon needs at least 3 points");
                }
                List<PlanarPoint> corners = new ArrayList<>();
                for (int i = 0; i < points.size(); i++) {
                    JsonNode xy = points.get(i);
                    String at = keyPath + ".points[" + i + "]";
                    if (!xy.isArray() || xy.size() != 2 || !xy.get(0).isNumber() || !xy.get(1).isNumber()) {
                        throw errors.at(at, "a polygon point is [x, y]");
                    }
                    corners.add(new PlanarPoint(coordinate(xy.get(0), at + "[0]", errors),
                            coordinate(xy.get(1), at + "[1]", errors)));
                }
                double zmin = node.hasNonNull("zmin") ? coordinate(node.get("zmin"), keyPath + ".zmin", errors)
                        : Double.NEGATIVE_INFINITY;
                double zmax = node.hasNonNull("zmax") ? coordinate(node.get("zmax"), keyPath + ".zmax", errors)
                        : Double.POSITIVE_INFINITY;
                if (zmin > zmax) {
                    throw errors.at(keyPath + ".zmax", "must not be below zmin");
                }
                return new PrismObstacle(corners, zmin, zmax);
            }
            case "ball", "column" -> {
                String shape = "a " + type;
                onlyKeys(node, keyPath, shape, "'center' and 'radiusMm'", errors, "center", "radiusMm");
                if (!node.hasNonNull("center") || !node.hasNonNull("radiusMm")) {
                    throw errors.at(keyPath, shape + " needs 'center' and 'radiusMm'");
                }
                ItemPosition center = point(node.get("center"), keyPath + ".center", errors);
                JsonNode radius = node.get("radiusMm");
                if (!radius.isNumber() || !(radius.asDouble() >= 0 && radius.asDouble() <= maxCoordinateMm)) {
                    throw errors.at(keyPath + ".radiusMm", "must be a number of millimetres from 0 to "
                            + plain(maxCoordinateMm) + ", not " + value(radius));
                }
                return new RoundObstacle(center, radius.asDouble(), type.equals("column"));
            }
            default -> throw errors.at(keyPath + ".type", "unknown obstacle type '" + type + "'; known types: "
                    + String.join(", ", TYPES));
        }
    }

    /** Refuses the keys of other obstacle types: {@code shape} has the keys {@code allowed} only. */
    private static <E extends Exception> void onlyKeys(JsonNode node, String keyPath, String shape, String allowedText,
                                                       Errors<E> errors, String... allowed) throws E {
        List<String> allowedKeys = Arrays.asList(allowed);
        for (Map.Entry<String, String> key : KEY_OWNERS.entrySet()) {
            if (node.hasNonNull(key.getKey()) && !allowedKeys.contains(key.getKey())) {
                throw errors.at(keyPath + "." + key.getKey(), shape + " has " + allowedText + " only; '" + key.getKey()
                        + "' is for " + key.getValue());
            }
        }
    }

    /** A written point [x, y, z], each coordinate within the limit. */
    private <E extends Exception> ItemPosition point(JsonNode xyz, String keyPath, Errors<E> errors) throws E {
        if (!xyz.isArray() || xyz.size() != 3 || !xyz.get(0).isNumber() || !xyz.get(1).isNumber()
                || !xyz.get(2).isNumber()) {
            throw errors.at(keyPath, "a point is [x, y, z] in millimetres");
        }
        return new ItemPosition(coordinate(xyz.get(0), keyPath + "[0]", errors),
                coordinate(xyz.get(1), keyPath + "[1]", errors), coordinate(xyz.get(2), keyPath + "[2]", errors));
    }

    /** A written coordinate: a number within ±{@link #maxCoordinateMm}. */
    private <E extends Exception> double coordinate(JsonNode value, String keyPath, Errors<E> errors) throws E {
        if (!value.isNumber() || !(value.asDouble() >= -maxCoordinateMm && value.asDouble() <= maxCoordinateMm)) {
            throw errors.at(keyPath, "a coordinate must be a number of millimetres from " + plain(-maxCoordinateMm)
                    + " to " + plain(maxCoordinateMm) + ", not " + value(value));
        }
        return value.asDouble();
    }

    /** A number as the messages give it (as Java prints a double: {@code -1.0}); anything else as JSON. */
    private static String value(JsonNode value) {
        return value.isNumber() ? String.valueOf(value.asDouble()) : value.toString();
    }

    /** A limit as people write it: 1,000,000,000, or 6.283. */
    private static String plain(double value) {
        if (value == Math.rint(value) && Math.abs(value) < 1e15) {
            return String.format(Locale.ROOT, "%,d", (long) value);
        }
        return String.format(Locale.ROOT, "%.3f", value);
    }

    private static <E extends Exception> JsonNode field(JsonNode node, String key, String keyPath, Errors<E> errors)
            throws E {
        JsonNode value = node.get(key);
        if (value == null || value.isNull()) {
            throw errors.at(keyPath, "missing field '" + key + "'");
        }
        return value;
    }

    private <E extends Exception> String text(JsonNode node, String key, String keyPath, Errors<E> errors) throws E {
        JsonNode value = node.get(key);
        if (value == null || value.isNull()) {
            throw errors.at(keyPath, written ? "missing key '" + key + "'" : "missing field '" + key + "'");
        }
        if (!value.isTextual()) {
            throw errors.at(keyPath + "." + key, "must be a string");
        }
        return value.asText();
    }

    private static <E extends Exception> double number(JsonNode node, String key, String keyPath, Errors<E> errors)
            throws E {
        JsonNode value = field(node, key, keyPath, errors);
        if (!value.isNumber()) {
            throw errors.at(keyPath + "." + key, "must be a number");
        }
        return value.asDouble();
    }

    /** A number, or {@code unbounded} where the field is null (how the writer spells an infinite bound). */
    private static <E extends Exception> double bound(JsonNode node, String key, String keyPath, double unbounded,
                                                      Errors<E> errors) throws E {
        JsonNode value = node.get(key);
        if (value == null) {
            throw errors.at(keyPath, "missing field '" + key + "'");
        }
        return value.isNull() ? unbounded : number(node, key, keyPath, errors);
    }

    private static <E extends Exception> ItemPosition triple(JsonNode node, String key, String keyPath,
                                                             Errors<E> errors) throws E {
        JsonNode xyz = field(node, key, keyPath, errors);
        if (!xyz.isArray()) {
            throw errors.at(keyPath + "." + key, "must be an array");
        }
        if (xyz.size() != 3 || !xyz.get(0).isNumber() || !xyz.get(1).isNumber() || !xyz.get(2).isNumber()) {
            throw errors.at(keyPath + "." + key, "must be [x, y, z]");
        }
        return new ItemPosition(xyz.get(0).asDouble(), xyz.get(1).asDouble(), xyz.get(2).asDouble());
    }
}
