package org.starl.sim.json;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.ArrayList;
import java.util.List;
import org.starl.runtime.geom.BoxObstacle;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacle;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.PlanarPoint;
import org.starl.runtime.geom.PrismObstacle;
import org.starl.runtime.geom.RoundObstacle;

/**
 * Reads the obstacle objects of the trace format (docs/reference/trace.md, written by the
 * runtime's {@code TraceWriter}) from JSON trees: a {@code box} ({@code min}, {@code max}), a
 * {@code polygon} prism ({@code points}, {@code zmin}, {@code zmax}; null for an unbounded end),
 * a {@code ball} or a {@code column} ({@code center}, {@code radiusMm}). It reads trees, not bound
 * records, so that it runs wherever Jackson's tree model does (Android among them). Every error
 * goes to the caller's {@link Errors} with the key path of the field, so each reader reports it
 * in its own exception with its own location.
 */
public final class ObstacleJson {

    /** How the caller refuses a field. */
    @FunctionalInterface
    public interface Errors<E extends Exception> {
        /** The error at {@code keyPath} (as {@code a.b[2].c}; the list's own path for the list). */
        E at(String keyPath, String message);
    }

    private ObstacleJson() {
    }

    /** The obstacles of the array {@code list}, which is at {@code keyPath}. */
    public static <E extends Exception> Obstacles list(JsonNode list, String keyPath, Errors<E> errors) throws E {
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
    public static <E extends Exception> Obstacle obstacle(JsonNode node, String keyPath, Errors<E> errors) throws E {
        if (!node.isObject()) {
            throw errors.at(keyPath, "must be an object");
        }
        String type = text(node, "type", keyPath, errors);
        try {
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
        } catch (IllegalArgumentException e) {
            throw errors.at(keyPath, "a malformed " + type + ": " + e.getMessage());
        }
    }

    private static <E extends Exception> JsonNode field(JsonNode node, String key, String keyPath, Errors<E> errors)
            throws E {
        JsonNode value = node.get(key);
        if (value == null || value.isNull()) {
            throw errors.at(keyPath, "missing field '" + key + "'");
        }
        return value;
    }

    private static <E extends Exception> String text(JsonNode node, String key, String keyPath, Errors<E> errors)
            throws E {
        JsonNode value = field(node, key, keyPath, errors);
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
