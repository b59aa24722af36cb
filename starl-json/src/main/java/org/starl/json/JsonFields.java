package org.starl.json;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Iterator;
import java.util.List;
import java.util.TreeSet;

/**
 * The keys of one JSON object of a {@link JsonDocument}, read strictly and by type, as a format's
 * reader goes through a file: a key it does not know, a missing key and a value of the wrong type
 * are each an error at the value's line and column, naming its key path. An optional key given
 * as {@code null} counts as left out.
 *
 * @param <E> the format's exception
 */
public final class JsonFields<E extends Exception> {
    private final JsonDocument<E> document;
    private final JsonNode node;
    private final String path;

    JsonFields(JsonDocument<E> document, JsonNode node, String path) {
        this.document = document;
        this.node = node;
        this.path = path;
    }

    /** The object's key path, "" for the document's own object. */
    public String path() {
        return path;
    }

    /** The path of this object's key {@code key}: {@code positions.port}. */
    public String at(String key) {
        return path.isEmpty() ? key : path + "." + key;
    }

    /** The document, to refuse a value this object's reader checked. */
    public JsonDocument<E> document() {
        return document;
    }

    /** Refuses any key but {@code known}: {@code unknown key 'colour'; known keys here: a, b}, at the key. */
    public JsonFields<E> only(String... known) throws E {
        List<String> allowed = Arrays.asList(known);
        Iterator<String> names = node.fieldNames();
        while (names.hasNext()) {
            String name = names.next();
            if (!allowed.contains(name)) {
                throw document.keyError(at(name), path, "unknown key '" + name + "'; known keys here: "
                        + String.join(", ", new TreeSet<>(allowed)));
            }
        }
        return this;
    }

    /** Whether {@code key} is given, and not as null. */
    public boolean has(String key) {
        return node.hasNonNull(key);
    }

    /** The value of {@code key}, which must be given: {@code positions: missing} otherwise. */
    public JsonNode value(String key) throws E {
        if (!has(key)) {
            throw document.error(at(key), "missing");
        }
        return node.get(key);
    }

    /** The object at {@code key}, which must be given. */
    public JsonFields<E> object(String key) throws E {
        JsonNode value = value(key);
        if (!value.isObject()) {
            throw document.error(at(key), "expected an object, found " + JsonDocument.describe(value));
        }
        return new JsonFields<>(document, value, at(key));
    }

    /** The object at {@code key}, or null if it is left out. */
    public JsonFields<E> optionalObject(String key) throws E {
        return has(key) ? object(key) : null;
    }

    /** The array at {@code key}, which must be given. */
    public JsonNode array(String key) throws E {
        JsonNode value = value(key);
        if (!value.isArray()) {
            throw document.error(at(key), "expected an array, found " + JsonDocument.describe(value));
        }
        return value;
    }

    /** The integer at {@code key} (from -2,147,483,648 to 2,147,483,647), which must be given. */
    public int integer(String key) throws E {
        JsonNode value = value(key);
        if (!value.isIntegralNumber()) {
            throw document.error(at(key), "expected an integer, found " + JsonDocument.describe(value));
        }
        if (!value.canConvertToInt()) {
            throw document.error(at(key), "expected an integer from -2,147,483,648 to 2,147,483,647, found " + value);
        }
        return value.intValue();
    }

    /** The integer at {@code key}, or null if it is left out. */
    public Integer optionalInteger(String key) throws E {
        return has(key) ? integer(key) : null;
    }

    /** The number at {@code key}, which must be given. */
    public double number(String key) throws E {
        JsonNode value = value(key);
        if (!value.isNumber()) {
            throw document.error(at(key), "expected a number, found " + JsonDocument.describe(value));
        }
        return value.doubleValue();
    }

    /** The number at {@code key}, or null if it is left out. */
    public Double optionalNumber(String key) throws E {
        return has(key) ? number(key) : null;
    }

    /** The string at {@code key}, which must be given. */
    public String string(String key) throws E {
        JsonNode value = value(key);
        if (!value.isTextual()) {
            throw document.error(at(key), "expected a string, found " + JsonDocument.describe(value));
        }
        return value.textValue();
    }

    /** The string at {@code key}, or null if it is left out. */
    public String optionalString(String key) throws E {
        return has(key) ? string(key) : null;
    }

    /** The array of strings at {@code key}, or null if it is left out. */
    public List<String> optionalStrings(String key) throws E {
        if (!has(key)) {
            return null;
        }
        JsonNode array = array(key);
        List<String> strings = new ArrayList<>();
        for (int i = 0; i < array.size(); i++) {
            JsonNode value = array.get(i);
            if (!value.isTextual()) {
                throw document.error(at(key) + "[" + i + "]", "expected a string, found " + JsonDocument.describe(value));
            }
            strings.add(value.textValue());
        }
        return strings;
    }
}
