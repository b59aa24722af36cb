package org.starl.runtime.platform;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * A platform's own section of a robot config (docs/deployment.md, {@code platform}): how to
 * reach the robot, as keys and values (strings, integers, other numbers, booleans). The
 * platform reads and checks it; every complaint is a {@link LinkSettingsException} naming the
 * key, which {@code starl run} reports with the file.
 */
public final class LinkSettings {
    private final Map<String, Object> values;
    private final Path baseDir;

    /** Settings of {@code values}; relative paths are resolved against {@code baseDir}. */
    public LinkSettings(Map<String, Object> values, Path baseDir) {
        this.values = Collections.unmodifiableMap(new LinkedHashMap<>(values));
        this.baseDir = baseDir;
    }

    /** Rejects any key but {@code keys}, naming the first other one and what {@code platform} takes. */
    public void allowOnly(String platform, String... keys) {
        List<String> allowed = Arrays.asList(keys);
        for (String key : values.keySet()) {
            if (!allowed.contains(key)) {
                throw invalid(key, "not a setting of " + platform + " (it takes " + String.join(", ", allowed) + ")");
            }
        }
    }

    /** The string at {@code key}, or null if it is absent. */
    public String text(String key) {
        Object value = values.get(key);
        if (value != null && !(value instanceof String)) {
            throw invalid(key, "expected a string, found " + value);
        }
        return (String) value;
    }

    /** The string at {@code key}; its absence is an error. */
    public String requiredText(String key) {
        return required(key, text(key));
    }

    /** The integer at {@code key}, or null if it is absent. */
    public Integer integer(String key) {
        Object value = values.get(key);
        if (value != null && !(value instanceof Integer)) {
            throw invalid(key, "expected an integer, found " + value);
        }
        return (Integer) value;
    }

    /** The path at {@code key}, resolved against the config's directory; its absence is an error. */
    public Path requiredPath(String key) {
        return baseDir.resolve(requiredText(key)).normalize();
    }

    /** A UDP or TCP port at {@code key}, or {@code fallback} if it is absent. */
    public int port(String key, int fallback) {
        Integer port = integer(key);
        if (port == null) {
            return fallback;
        }
        if (port < 1 || port > 65535) {
            throw invalid(key, "a port is in 1..65535, was " + port);
        }
        return port;
    }

    /** The keys given, in the file's order. */
    public List<String> keys() {
        return new ArrayList<>(values.keySet());
    }

    /** A complaint about {@code key}, to throw. */
    public LinkSettingsException invalid(String key, String message) {
        return new LinkSettingsException(key, message);
    }

    private <T> T required(String key, T value) {
        if (value == null) {
            throw invalid(key, "missing");
        }
        return value;
    }
}
