package org.starl.json;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonToken;
import java.io.IOException;
import java.util.HashSet;
import java.util.Set;

/**
 * Where a value of a JSON text starts, by key path ({@code robots[1].platform}): so that checks
 * made after parsing can still name the line and column of what they reject. The text is read
 * again for each question, which only errors ask, so nothing is kept for the many values no
 * error names.
 */
public final class JsonLocator {
    private final JsonFactory factory;
    private final String json;

    /** Locates in {@code json}, read with {@code factory}. */
    public JsonLocator(JsonFactory factory, String json) {
        this.factory = factory;
        this.json = json;
    }

    /**
     * Where the value at {@code keyPath} starts or, if there is none, its nearest enclosing value
     * that exists; null if not even the document's own value can be read.
     */
    public JsonLocation find(String keyPath) {
        Set<String> enclosing = new HashSet<>();
        for (String path = keyPath; !path.isEmpty(); path = parent(path)) {
            enclosing.add(path);
        }
        enclosing.add("");
        JsonLocation best = null;
        int bestLength = -1;
        try (JsonParser parser = factory.createParser(json)) {
            JsonKeyPath path = new JsonKeyPath();
            JsonToken token;
            while ((token = parser.nextToken()) != null) {
                if (path.advance(token, parser)) {
                    String here = path.toString();
                    if (here.equals(keyPath)) {
                        return parser.currentTokenLocation();
                    }
                    if (here.length() > bestLength && enclosing.contains(here)) {
                        best = parser.currentTokenLocation();
                        bestLength = here.length();
                    }
                }
            }
        } catch (IOException e) {
            // The text does not read to the end: the best location found before the error stands.
        }
        return best;
    }

    /**
     * Where the key of the member at {@code keyPath} ({@code robots[0].spacing}) is written, for an
     * error about the key itself; else as {@link #find}.
     */
    public JsonLocation findKey(String keyPath) {
        try (JsonParser parser = factory.createParser(json)) {
            JsonKeyPath path = new JsonKeyPath();
            JsonToken token;
            while ((token = parser.nextToken()) != null) {
                path.advance(token, parser);
                if (token == JsonToken.FIELD_NAME && path.toString().equals(keyPath)) {
                    return parser.currentTokenLocation();
                }
            }
        } catch (IOException e) {
            // The text does not read to the end: look for the nearest enclosing value instead.
        }
        return find(keyPath);
    }

    /** The line of {@link #find}, or 0 if unknown. */
    public int line(String keyPath) {
        JsonLocation location = find(keyPath);
        return location == null ? 0 : location.getLineNr();
    }

    /** The column of {@link #find}, or 0 if unknown. */
    public int column(String keyPath) {
        JsonLocation location = find(keyPath);
        return location == null ? 0 : location.getColumnNr();
    }

    private static String parent(String path) {
        int cut = Math.max(path.lastIndexOf('.'), path.lastIndexOf('['));
        return cut < 0 ? "" : path.substring(0, cut);
    }
}
