package org.starl.json;

import com.fasterxml.jackson.databind.JsonNode;
import java.nio.file.Path;

/**
 * A JSON file read as a tree by {@link StrictJson}, with what it takes to refuse any of its values
 * where it stands: the file, the line and column, the key path ({@code positions.port}) and the
 * message, as {@link FileLocation} renders them. The checks a format makes on the tree, after
 * parsing, report through it, so a wrong value is named as precisely as a syntax error.
 *
 * @param <E> the format's exception
 */
public final class JsonDocument<E extends Exception> {
    private final StrictJson<E> json;
    private final Path file;
    private final JsonNode root;
    private final JsonLocator locator;

    JsonDocument(StrictJson<E> json, Path file, String text, JsonNode root) {
        this.json = json;
        this.file = file;
        this.root = root;
        this.locator = new JsonLocator(json.factory(), text);
    }

    /** The file the text came from, as errors name it. */
    public Path file() {
        return file;
    }

    /** The document's object, to read its keys. */
    public JsonFields<E> fields() {
        return new JsonFields<>(this, root, "");
    }

    /** The error about the value at {@code keyPath}, at its line and column (or its nearest enclosing value's, if it is absent). */
    public E error(String keyPath, String message) {
        return json.error(file, locator.find(keyPath), keyPath, message);
    }

    /**
     * The error about the key written at {@code keyPath} (an unknown key), at the key's line and
     * column, naming {@code shownPath}, the object that holds it.
     */
    public E keyError(String keyPath, String shownPath, String message) {
        return json.error(file, locator.findKey(keyPath), shownPath, message);
    }

    /** How the obstacle codec refuses a field of this document: at the field. */
    public ObstacleJson.Errors<E> obstacleErrors() {
        return this::error;
    }

    /** What a value is, for a message: {@code "nine"} (a string, quoted), {@code 12}, {@code an object}, {@code null}. */
    static String describe(JsonNode value) {
        if (value == null || value.isNull() || value.isMissingNode()) {
            return "null";
        }
        if (value.isObject()) {
            return "an object";
        }
        if (value.isArray()) {
            return "an array";
        }
        return value.toString();
    }
}
