package org.starl.sim.scenario;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonToken;
import java.io.IOException;
import java.util.ArrayDeque;
import java.util.Deque;
import java.util.HashMap;
import java.util.Map;

/**
 * Where each value of a JSON document starts, by key path ({@code robots[1].platform}): so
 * that checks made after parsing can still name the line of what they reject.
 */
final class JsonLocations {
    private final Map<String, JsonLocation> starts = new HashMap<>();
    private String firstNonFinite;

    private JsonLocations() {
    }

    /** Indexes {@code json}, which must already be known to parse. */
    static JsonLocations of(String json) throws IOException {
        JsonLocations locations = new JsonLocations();
        try (JsonParser parser = new JsonFactory().createParser(json)) {
            Deque<Object> path = new ArrayDeque<>();
            Deque<int[]> indexes = new ArrayDeque<>();
            JsonToken token;
            while ((token = parser.nextToken()) != null) {
                switch (token) {
                    case FIELD_NAME -> {
                        path.removeLast();
                        path.addLast(parser.currentName());
                    }
                    case START_OBJECT, START_ARRAY -> {
                        locations.record(path, indexes, parser.currentTokenLocation());
                        path.addLast(token == JsonToken.START_OBJECT ? "" : -1);
                        indexes.addLast(new int[] {-1});
                    }
                    case END_OBJECT, END_ARRAY -> {
                        path.removeLast();
                        indexes.removeLast();
                    }
                    default -> {
                        locations.record(path, indexes, parser.currentTokenLocation());
                        if (token == JsonToken.VALUE_NUMBER_FLOAT && locations.firstNonFinite == null
                                && !Double.isFinite(parser.getDoubleValue())) {
                            // 1e400 reads as infinity: no quantity of a scenario is infinite.
                            locations.firstNonFinite = render(path);
                        }
                    }
                }
            }
        }
        return locations;
    }

    private void record(Deque<Object> path, Deque<int[]> indexes, JsonLocation location) {
        if (!path.isEmpty() && path.peekLast() instanceof Integer) {
            int[] index = indexes.peekLast();
            index[0]++;
            path.removeLast();
            path.addLast(index[0]);
        }
        starts.put(render(path), location);
    }

    private static String render(Iterable<Object> path) {
        StringBuilder text = new StringBuilder();
        for (Object step : path) {
            if (step instanceof Integer index) {
                text.append('[').append(index).append(']');
            } else if (!step.toString().isEmpty()) {
                text.append(text.length() == 0 ? "" : ".").append(step);
            }
        }
        return text.toString();
    }

    /** The key path of the first number too large to be finite (e.g. {@code 1e400}), or null if none. */
    String firstNonFinite() {
        return firstNonFinite;
    }

    /** The line where the value at {@code keyPath} starts, or of its nearest enclosing value; 0 if unknown. */
    int line(String keyPath) {
        JsonLocation location = find(keyPath);
        return location == null ? 0 : location.getLineNr();
    }

    /** The column where the value at {@code keyPath} starts, or 0. */
    int column(String keyPath) {
        JsonLocation location = find(keyPath);
        return location == null ? 0 : location.getColumnNr();
    }

    private JsonLocation find(String keyPath) {
        String path = keyPath;
        while (true) {
            JsonLocation location = starts.get(path);
            if (location != null || path.isEmpty()) {
                return location;
            }
            int cut = Math.max(path.lastIndexOf('.'), path.lastIndexOf('['));
            path = cut < 0 ? "" : path.substring(0, cut);
        }
    }
}
