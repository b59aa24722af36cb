package org.starl.sim.scenario;

import com.fasterxml.jackson.core.JsonLocation;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import org.starl.runtime.geom.ItemPosition;
import org.starl.json.JsonLocator;

/**
 * The keys of one scenario file as its checks see them: each error located at its key's line
 * and column ({@link ScenarioException}), and the checks every part of a scenario uses: a key
 * present, a number in its range (the message says the range), a point and its coordinates.
 */
final class ScenarioKeys {
    private final Path file;
    private final JsonLocator locations;

    ScenarioKeys(Path file, JsonLocator locations) {
        this.file = file;
        this.locations = locations;
    }

    /** The file the keys are in. */
    Path file() {
        return file;
    }

    /** The error {@code message} about the key at {@code keyPath}, located in the file. */
    ScenarioException error(String keyPath, String message) {
        JsonLocation at = locations.find(keyPath);
        return new ScenarioException(file, at == null ? 0 : at.getLineNr(), at == null ? 0 : at.getColumnNr(), keyPath,
                message);
    }

    /**
     * {@code value}, or {@code fallback} if absent; a value outside {@code [min, max]} is an error
     * that says the range, e.g. "must be a number of milliseconds from 0 to 3,600,000, not -5.0".
     */
    double within(Double value, double fallback, String keyPath, double min, double max, String unit)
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
    double positive(Double value, double fallback, String keyPath, double max, String unit)
            throws ScenarioException {
        if (value != null && !(value > 0 && value <= max)) {
            throw error(keyPath, "must be a positive number of " + unit + ", at most " + plain(max) + ", not "
                    + value);
        }
        return value == null ? fallback : value;
    }

    void probability(double p, String keyPath) throws ScenarioException {
        if (!(p >= 0 && p <= 1)) {
            throw error(keyPath, "must be a probability between 0 and 1, not " + p);
        }
    }

    /** A limit as people write it: 3,600,000, or 6.283. */
    static String plain(double value) {
        if (value == Math.rint(value) && Math.abs(value) < 1e15) {
            return String.format(Locale.ROOT, "%,d", (long) value);
        }
        return String.format(Locale.ROOT, "%.3f", value);
    }

    /** A key that must be present: reported on the object that lacks it. */
    void require(Object value, String objectPath, String key) throws ScenarioException {
        if (value == null) {
            throw error(objectPath, key == null ? "must be an object, not null" : "missing key '" + key + "'");
        }
    }

    /** [x, y, z], or [x, y] (z = 0) where {@code planarAllowed}. */
    ItemPosition point(List<Double> xyz, String keyPath, boolean planarAllowed) throws ScenarioException {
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
    double coordinate(Double value, String keyPath) throws ScenarioException {
        double max = ScenarioLimits.MAX_COORDINATE_MM;
        if (!(value >= -max && value <= max)) {
            throw error(keyPath, "a coordinate must be a number of millimetres from " + plain(-max) + " to "
                    + plain(max) + ", not " + value);
        }
        return value;
    }

    private static boolean containsNull(List<?> values) {
        for (Object value : values) {
            if (value == null) {
                return true;
            }
        }
        return false;
    }
}
