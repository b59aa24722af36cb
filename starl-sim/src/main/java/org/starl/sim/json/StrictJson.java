package org.starl.sim.json;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.StreamReadFeature;
import com.fasterxml.jackson.core.exc.InputCoercionException;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.JsonMappingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.MapperFeature;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.exc.InvalidFormatException;
import com.fasterxml.jackson.databind.exc.MismatchedInputException;
import com.fasterxml.jackson.databind.exc.UnrecognizedPropertyException;
import com.fasterxml.jackson.databind.json.JsonMapper;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.CharBuffer;
import java.nio.charset.CharsetDecoder;
import java.nio.charset.CoderResult;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collection;
import java.util.List;
import java.util.Locale;
import java.util.TreeSet;

/**
 * The strict reading of a JSON file into records, as every StarL file format is read (scenarios,
 * sweeps): UTF-8 only, a size limit before anything is read, unknown keys, nulls for primitives,
 * trailing tokens, scalar coercion, fractions for integers and duplicate keys all refused, and
 * each of Jackson's errors turned into one of the format's own errors at the file's line,
 * column and key path, in the project's words. {@code E} is the format's exception.
 *
 * @param <E> the exception the format's reader throws
 */
public final class StrictJson<E extends Exception> {
    /** Makes the format's exception: at {@code line} and {@code column} (0 when unknown), the key path possibly empty. */
    public interface Errors<E extends Exception> {
        E error(Path file, int line, int column, String keyPath, String message);
    }

    private final JsonFactory factory;
    private final Errors<E> errors;
    private final ObjectMapper mapper;

    /** A reader whose parsers are {@code factory}'s (its limits) and whose errors {@code errors} makes. */
    public StrictJson(JsonFactory factory, Errors<E> errors) {
        this.factory = factory;
        this.errors = errors;
        this.mapper = JsonMapper.builder(factory)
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

    /**
     * The text of {@code file}, refused unread if it has more than {@code maxBytes} bytes
     * ({@code limitText} says the limit, e.g. {@code "a scenario has at most %,d (16 MiB)"}), and
     * refused at the line and column of the first byte that is not UTF-8.
     */
    public String read(Path file, long maxBytes, String limitText) throws E {
        try {
            long bytes = Files.size(file);
            if (bytes > maxBytes) {
                // Refused before it is read: nothing of its size is allocated.
                throw errors.error(file, 0, 0, "", String.format(Locale.ROOT, "the file has %,d bytes; " + limitText,
                        bytes, maxBytes));
            }
            return decode(file, Files.readAllBytes(file));
        } catch (NoSuchFileException e) {
            throw errors.error(file, 0, 0, "", "no such file");
        } catch (IOException e) {
            throw errors.error(file, 0, 0, "", "cannot read the file: " + e.getMessage());
        }
    }

    /** The file's text; a byte sequence that is not UTF-8 is an error at its line and column. */
    private String decode(Path file, byte[] bytes) throws E {
        ByteBuffer in = ByteBuffer.wrap(bytes);
        // UTF-8 never decodes to more UTF-16 characters than it has bytes.
        CharBuffer out = CharBuffer.allocate(bytes.length);
        CharsetDecoder utf8 = StandardCharsets.UTF_8.newDecoder();
        CoderResult result = utf8.decode(in, out, true);
        if (!result.isError()) {
            result = utf8.flush(out);
        }
        if (!result.isError()) {
            return out.flip().toString();
        }
        String before = out.flip().toString();
        int line = 1;
        int lineStart = 0;
        for (int i = 0; i < before.length(); i++) {
            if (before.charAt(i) == '\n') {
                line++;
                lineStart = i + 1;
            }
        }
        throw errors.error(file, line, before.codePointCount(lineStart, before.length()) + 1, "",
                String.format(Locale.ROOT, "the file is not UTF-8 text: byte 0x%02X (at byte %,d) cannot start or "
                        + "continue a character here", bytes[in.position()] & 0xFF, in.position()));
    }

    /** {@code json}, the text of {@code file}, as a tree, read as strictly as {@link #parse} reads it. */
    public JsonNode tree(Path file, String json) throws E {
        return parse(file, json, JsonNode.class);
    }

    /** {@code json}, the text of {@code file}, as a {@code type}; Jackson's errors as the format's, located. */
    public <T> T parse(Path file, String json, Class<T> type) throws E {
        try {
            return mapper.readValue(json, type);
        } catch (UnrecognizedPropertyException e) {
            // The path ends at the unknown key itself: the error stands at the key (Jackson's own
            // location is where it stopped reading, past the key's value), naming the object that holds it.
            List<JsonMappingException.Reference> path = e.getPath();
            JsonLocation at = new JsonLocator(factory, json).findKey(render(path));
            at = at != null ? at : e.getLocation();
            throw errors.error(file, at == null ? 0 : at.getLineNr(), at == null ? 0 : at.getColumnNr(),
                    render(path.subList(0, Math.max(0, path.size() - 1))), "unknown key '" + e.getPropertyName()
                    + "'; known keys here: " + String.join(", ", sorted(e.getKnownPropertyIds())));
        } catch (InvalidFormatException e) {
            throw located(file, e, "expected " + describe(e.getTargetType()) + ", found " + quote(e.getValue()));
        } catch (MismatchedInputException e) {
            String message = e.getOriginalMessage();
            throw located(file, e, "expected " + describe(e.getTargetType()) + ", found " + foundToken(message));
        } catch (JsonMappingException e) {
            if (e.getCause() instanceof InputCoercionException) {
                throw located(file, e, "expected an integer from -2,147,483,648 to 2,147,483,647, found a larger one");
            }
            throw located(file, e, "a value of a form this key does not take");
        } catch (JsonProcessingException e) {
            JsonLocation at = e.getLocation();
            throw errors.error(file, at == null ? 0 : at.getLineNr(), at == null ? 0 : at.getColumnNr(), "",
                    "invalid JSON: " + JsonSyntax.describe(e, json, "file"));
        }
    }

    private E located(Path file, JsonMappingException e, String message) {
        JsonLocation at = e.getLocation();
        return errors.error(file, at == null ? 0 : at.getLineNr(), at == null ? 0 : at.getColumnNr(),
                render(e.getPath()), message);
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

    /** A value as a message shows it: a string in double quotes, anything else as Java prints it. */
    public static String quote(Object value) {
        return value instanceof String text ? "\"" + text + "\"" : String.valueOf(value);
    }
}
