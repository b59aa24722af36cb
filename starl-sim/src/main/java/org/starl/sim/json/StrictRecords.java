package org.starl.sim.json;

import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.StreamReadFeature;
import com.fasterxml.jackson.core.exc.InputCoercionException;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.JsonMappingException;
import com.fasterxml.jackson.databind.MapperFeature;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.exc.InvalidFormatException;
import com.fasterxml.jackson.databind.exc.MismatchedInputException;
import com.fasterxml.jackson.databind.exc.UnrecognizedPropertyException;
import com.fasterxml.jackson.databind.json.JsonMapper;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collection;
import java.util.List;
import java.util.TreeSet;
import org.starl.json.JsonLocator;
import org.starl.json.JsonSyntax;
import org.starl.json.StrictJson;

/**
 * The strict binding of a JSON file to records, for the simulator's formats (scenarios, sweeps),
 * which only the JVM reads: unknown keys, nulls for primitives, trailing tokens, scalar coercion,
 * fractions for integers and duplicate keys refused, and each of Jackson's binding errors turned
 * into one of the format's own errors at the file's line, column and key path. The file itself
 * (its size, UTF-8), the syntax and the rendering of every error are {@link StrictJson}'s, the
 * reader the phone uses too; only the binding, which does not work on Android 8, is here.
 *
 * @param <E> the exception the format's reader throws
 */
public final class StrictRecords<E extends Exception> {
    private final StrictJson<E> json;
    private final ObjectMapper mapper;

    /** Binds what {@code json} reads, with its parsers' limits, its errors as the format's. */
    public StrictRecords(StrictJson<E> json) {
        this.json = json;
        this.mapper = JsonMapper.builder(json.factory())
                .enable(DeserializationFeature.FAIL_ON_UNKNOWN_PROPERTIES)
                .enable(DeserializationFeature.FAIL_ON_NULL_FOR_PRIMITIVES)
                .enable(DeserializationFeature.FAIL_ON_TRAILING_TOKENS)
                .disable(MapperFeature.ALLOW_COERCION_OF_SCALARS)
                .disable(DeserializationFeature.ACCEPT_FLOAT_AS_INT)
                .enable(DeserializationFeature.FAIL_ON_READING_DUP_TREE_KEY)
                // A key given twice would otherwise be read as its last value, silently.
                .enable(StreamReadFeature.STRICT_DUPLICATE_DETECTION)
                .build();
    }

    /** {@code json}, the text of {@code file}, as a {@code type}; Jackson's errors as the format's, located. */
    public <T> T parse(Path file, String text, Class<T> type) throws E {
        try {
            return mapper.readValue(text, type);
        } catch (UnrecognizedPropertyException e) {
            // The path ends at the unknown key itself: the error stands at the key (Jackson's own
            // location is where it stopped reading, past the key's value), naming the object that holds it.
            List<JsonMappingException.Reference> path = e.getPath();
            JsonLocation at = new JsonLocator(json.factory(), text).findKey(render(path));
            at = at != null ? at : e.getLocation();
            throw json.error(file, at,
                    render(path.subList(0, Math.max(0, path.size() - 1))), "unknown key '" + e.getPropertyName()
                    + "'; known keys here: " + String.join(", ", sorted(e.getKnownPropertyIds())));
        } catch (InvalidFormatException e) {
            throw located(file, e, "expected " + describe(e.getTargetType()) + ", found " + StrictJson.quote(e.getValue()));
        } catch (MismatchedInputException e) {
            String message = e.getOriginalMessage();
            throw located(file, e, "expected " + describe(e.getTargetType()) + ", found " + foundToken(message));
        } catch (JsonMappingException e) {
            if (e.getCause() instanceof InputCoercionException) {
                throw located(file, e, "expected an integer from -2,147,483,648 to 2,147,483,647, found a larger one");
            }
            throw located(file, e, "a value of a form this key does not take");
        } catch (JsonProcessingException e) {
            throw json.error(file, e.getLocation(), "", "invalid JSON: " + JsonSyntax.describe(e, text, "file"));
        }
    }

    private E located(Path file, JsonMappingException e, String message) {
        return json.error(file, e.getLocation(), render(e.getPath()), message);
    }

    private static String render(List<JsonMappingException.Reference> path) {
        StringBuilder text = new StringBuilder();
        for (JsonMappingException.Reference step : path) {
            if (step.getFieldName() != null) {
                text.append(text.length() == 0 ? "" : ".").append(step.getFieldName());
            } else if (step.getIndex() >= 0) {
                text.append('[').append(step.getIndex()).append(']');
            }
        }
        return text.toString();
    }

    private static List<String> sorted(Collection<Object> names) {
        TreeSet<String> sorted = new TreeSet<>();
        for (Object name : names) {
            sorted.add(String.valueOf(name));
        }
        return new ArrayList<>(sorted);
    }

    private static String describe(Class<?> type) {
        if (type == null) {
            return "another value";
        }
        if (type == Double.class || type == double.class) {
            return "a number";
        }
        if (type == Long.class || type == Integer.class || type == long.class || type == int.class) {
            return "an integer";
        }
        if (type == String.class) {
            return "a string";
        }
        if (List.class.isAssignableFrom(type)) {
            return "an array";
        }
        if (type.isRecord()) {
            return "an object";
        }
        return "a " + type.getSimpleName();
    }

    private static String foundToken(String jacksonMessage) {
        if (jacksonMessage.contains("from String value") || jacksonMessage.contains("String value")) {
            return "a string";
        }
        if (jacksonMessage.contains("from Array value") || jacksonMessage.contains("START_ARRAY")) {
            return "an array";
        }
        if (jacksonMessage.contains("from Object value") || jacksonMessage.contains("START_OBJECT")) {
            return "an object";
        }
        if (jacksonMessage.contains("Floating-point value") || jacksonMessage.contains("VALUE_NUMBER_FLOAT")) {
            return "a fractional number";
        }
        if (jacksonMessage.contains("Boolean value") || jacksonMessage.contains("VALUE_TRUE")
                || jacksonMessage.contains("VALUE_FALSE")) {
            return "a boolean";
        }
        if (jacksonMessage.contains("Integer value") || jacksonMessage.contains("VALUE_NUMBER_INT")) {
            return "a number";
        }
        if (jacksonMessage.contains("null")) {
            return "null";
        }
        return "something else (" + jacksonMessage.replaceAll("\\s+", " ") + ")";
    }
}
