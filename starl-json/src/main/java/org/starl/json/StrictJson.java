package org.starl.json;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.StreamReadFeature;
import com.fasterxml.jackson.core.exc.StreamConstraintsException;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.json.JsonMapper;
import java.io.IOException;
import java.nio.Buffer;
import java.nio.ByteBuffer;
import java.nio.CharBuffer;
import java.nio.charset.CharsetDecoder;
import java.nio.charset.CoderResult;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.Locale;

/**
 * The strict reading of a JSON file into a tree, as every StarL file format people write is read
 * (scenarios, sweeps, robot and phone configs): UTF-8 only, a size limit before anything is read,
 * the reader's limits while it reads, trailing tokens and duplicate keys refused (comments are not
 * JSON), and each of Jackson's errors turned into one of the format's own errors at the file's
 * line, column and key path, in the project's words ({@link FileLocation}). {@code E} is the
 * format's exception.
 *
 * <p>It reads trees ({@link JsonNode}) only, never binds records or other classes: Jackson's binding
 * of records does not work on Android 8, where the phone reads its config with this class. The
 * simulator's formats that are bound to records do that binding on top of this class, on the JVM.
 *
 * @param <E> the exception the format's reader throws
 */
public final class StrictJson<E extends Exception> {
    /** Makes the format's exception: at {@code line} and {@code column} (0 when unknown), the key path possibly empty. */
    public interface Errors<E extends Exception> {
        E error(Path file, int line, int column, String keyPath, String message);
    }

    private final JsonFactory factory;
    private final JsonReadLimits limits;
    private final Errors<E> errors;
    private final ObjectMapper mapper;

    /** A reader whose parsers are {@code factory}'s (its limits) and whose errors {@code errors} makes. */
    public StrictJson(JsonFactory factory, Errors<E> errors) {
        this(factory, null, errors);
    }

    /** A reader that enforces {@code limits} and names a limit passed in their words. */
    public StrictJson(JsonReadLimits limits, Errors<E> errors) {
        this(limits.newFactory(), limits, errors);
    }

    private StrictJson(JsonFactory factory, JsonReadLimits limits, Errors<E> errors) {
        this.factory = factory;
        this.limits = limits;
        this.errors = errors;
        this.mapper = JsonMapper.builder(factory)
                .enable(DeserializationFeature.FAIL_ON_TRAILING_TOKENS)
                .enable(DeserializationFeature.FAIL_ON_READING_DUP_TREE_KEY)
                // A key given twice would otherwise be read as its last value, silently.
                .enable(StreamReadFeature.STRICT_DUPLICATE_DETECTION)
                .build();
    }

    /** The factory of this reader's parsers, for a reader that locates values in the same text. */
    public JsonFactory factory() {
        return factory;
    }

    /** How this reader makes the format's errors. */
    public Errors<E> errors() {
        return errors;
    }

    /** The format's error at {@code at} (null: the file only) about the value at {@code keyPath}. */
    public E error(Path file, JsonLocation at, String keyPath, String message) {
        return errors.error(file, at == null ? 0 : at.getLineNr(), at == null ? 0 : at.getColumnNr(), keyPath, message);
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
            // Buffer.flip: CharBuffer.flip, of Java 9, is not on Android 8.
            return ((Buffer) out).flip().toString();
        }
        String before = ((Buffer) out).flip().toString();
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

    /**
     * {@code json}, the text of {@code file}, as a tree: invalid JSON, a key given twice, a second
     * value after the first and a limit passed are errors at their line and column; an empty text
     * is read as null.
     */
    public JsonNode tree(Path file, String json) throws E {
        JsonParser parser = null;
        try (JsonParser p = factory.createParser(json)) {
            parser = p;
            return mapper.readTree(p);
        } catch (StreamConstraintsException e) {
            if (limits == null) {
                throw error(file, e.getLocation(), "", "invalid JSON: beyond a limit of the JSON reader");
            }
            JsonReadLimits.Violation violation = limits.describe(e, parser);
            throw error(file, violation.location(), violation.keyPath(), violation.message());
        } catch (JsonProcessingException e) {
            throw error(file, e.getLocation(), "", "invalid JSON: " + JsonSyntax.describe(e, json, "file"));
        } catch (IOException e) {
            // A string is read without I/O; Jackson declares it all the same.
            throw error(file, null, "", "cannot read the JSON: " + e.getMessage());
        }
    }

    /**
     * The document of {@code json}, the text of {@code file}: its tree, which must be an object
     * ({@code what} names it in the error otherwise, e.g. {@code "a robot config"}), with the
     * means to refuse any of its values at its line and column.
     */
    public JsonDocument<E> document(Path file, String json, String what) throws E {
        if (json.trim().isEmpty()) {
            throw errors.error(file, 1, 1, "", "the file is empty; " + what + " is a JSON object");
        }
        JsonNode root = tree(file, json);
        JsonDocument<E> document = new JsonDocument<>(this, file, json, root);
        if (root == null || !root.isObject()) {
            throw document.error("", what + " is a JSON object, not " + JsonDocument.describe(root));
        }
        return document;
    }

    /** A value as a message shows it: a string in double quotes, anything else as Java prints it. */
    public static String quote(Object value) {
        return value instanceof String text ? "\"" + text + "\"" : String.valueOf(value);
    }
}
