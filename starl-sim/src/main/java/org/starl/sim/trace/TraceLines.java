package org.starl.sim.trace;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.exc.StreamConstraintsException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.Closeable;
import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.CharBuffer;
import java.nio.charset.CharsetDecoder;
import java.nio.charset.CoderResult;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.Iterator;
import java.util.Locale;
import java.util.Map;
import org.starl.json.JsonLocator;
import org.starl.json.JsonReadLimits;
import org.starl.json.JsonSyntax;

/**
 * The lines of a trace (JSON Lines, docs/simulator.md), each an object, read under the trace's
 * limits: what {@code starl check}, {@code plot} and {@code replay} all read through. The file's
 * size is checked before it is read and a line's length while it is read; a byte that is not
 * UTF-8, a line that is not a JSON object, one beyond the JSON reader's limits and a number too
 * large to be finite are errors naming the line and column. Blank lines are skipped.
 */
public final class TraceLines implements Closeable {
    /** The largest trace, bytes (1 GiB): readers hold the whole run in memory. */
    public static final long MAX_FILE_BYTES = 1L << 30;
    /** The longest line, bytes (16 MiB). */
    public static final int MAX_LINE_BYTES = 16 << 20;
    /** The most tokens (values, keys and ends of arrays and objects) of one line. */
    public static final long MAX_TOKENS_PER_LINE = 4_000_000;
    /** How deep arrays and objects may nest in a line. */
    public static final int MAX_NESTING_DEPTH = 32;
    /** The limits the JSON reader enforces on each line. */
    static final JsonReadLimits READ_LIMITS = new JsonReadLimits(MAX_NESTING_DEPTH, MAX_LINE_BYTES, 100, 1_000,
            MAX_TOKENS_PER_LINE);
    private static final JsonFactory FACTORY = READ_LIMITS.newFactory();
    private static final ObjectMapper MAPPER = new ObjectMapper(FACTORY);

    private final String file;
    private final InputStream in;
    private final CharsetDecoder utf8 = StandardCharsets.UTF_8.newDecoder()
            .onMalformedInput(CodingErrorAction.REPORT).onUnmappableCharacter(CodingErrorAction.REPORT);
    /** What was read of the file and not yet split into lines: {@code buffer[bufferStart, bufferEnd)}. */
    private final byte[] buffer = new byte[1 << 16];
    private int bufferStart;
    private int bufferEnd;
    /** The current line's bytes. */
    private byte[] bytes = new byte[8192];
    private long number;

    /** One line: its number (1-based), its text and its object. */
    public record Line(long number, String text, JsonNode node) {
    }

    private TraceLines(String file, InputStream in) {
        this.file = file;
        this.in = in;
    }

    /** Opens {@code file}; one larger than {@link #MAX_FILE_BYTES} is refused before any of it is read. */
    public static TraceLines open(Path file) throws TraceFormatException {
        String name = file.toString();
        try {
            long size = Files.size(file);
            if (size > MAX_FILE_BYTES) {
                throw new TraceFormatException(name, 0, String.format(Locale.ROOT,
                        "the trace has %,d bytes; a trace has at most %,d (1 GiB)", size, MAX_FILE_BYTES));
            }
            return new TraceLines(name, Files.newInputStream(file));
        } catch (NoSuchFileException e) {
            throw new TraceFormatException(name, 0, "no such file");
        } catch (IOException e) {
            throw new TraceFormatException(name, 0, "cannot read: " + e.getMessage());
        }
    }

    /** The file's name, as errors give it. */
    public String file() {
        return file;
    }

    /**
     * The header, the first line that is not blank: the run and its robots, checked
     * ({@link TraceHeader}). A trace without one is an error: empty, or starting with another event.
     */
    public TraceHeader header() throws TraceFormatException {
        String text = nextText();
        if (text == null) {
            throw new TraceFormatException(file, 0, "the trace is empty (expected a header line {\"ev\": \"meta\", ...})");
        }
        // Its robots are counted before the line is parsed into a tree, so a huge list builds nothing.
        TraceHeader.countRobots(this, number, text);
        return TraceHeader.of(this, new Line(number, text, parse(text)));
    }

    /** The next line that is not blank, or null at the end of the file. */
    public Line next() throws TraceFormatException {
        String text = nextText();
        return text == null ? null : new Line(number, text, parse(text));
    }

    /** An error at {@code keyPath} of {@code line} ("" for the line itself), located in its text. */
    public TraceFormatException error(Line line, String keyPath, String message) {
        return error(line.number(), line.text(), keyPath, message);
    }

    TraceFormatException error(long lineNumber, String text, String keyPath, String message) {
        JsonLocation at = keyPath.isEmpty() ? null : new JsonLocator(FACTORY, text).find(keyPath);
        return new TraceFormatException(file, lineNumber, at == null ? 0 : at.getColumnNr(),
                keyPath.isEmpty() ? message : keyPath + ": " + message);
    }

    TraceFormatException error(long lineNumber, JsonLocation at, String keyPath, String message) {
        return new TraceFormatException(file, lineNumber, at == null ? 0 : at.getColumnNr(),
                keyPath.isEmpty() ? message : keyPath + ": " + message);
    }

    /** The factory of every parser of a line, with the trace's limits. */
    static JsonFactory factory() {
        return FACTORY;
    }

    private JsonNode parse(String text) throws TraceFormatException {
        JsonNode node;
        try (JsonParser parser = FACTORY.createParser(text)) {
            try {
                node = MAPPER.readTree(parser);
                if (node != null && parser.nextToken() != null) {
                    throw new TraceFormatException(file, number, parser.currentTokenLocation().getColumnNr(),
                            "more after the line's JSON object; a trace has one object per line");
                }
            } catch (StreamConstraintsException e) {
                JsonReadLimits.Violation violation = READ_LIMITS.describe(e, parser);
                throw error(number, violation.location(), violation.keyPath(), violation.message());
            }
        } catch (JsonProcessingException e) {
            // In our words: the library's name its parser features ("ALLOW_COMMENTS") and internals.
            JsonLocation at = e.getLocation();
            throw new TraceFormatException(file, number, at == null ? 0 : at.getColumnNr(),
                    "not a JSON object: " + JsonSyntax.describe(e, text, "line"));
        } catch (IOException e) {
            throw new TraceFormatException(file, number, "cannot read: " + e.getMessage());
        }
        if (node == null || !node.isObject()) {
            throw new TraceFormatException(file, number, 1, "not a JSON object");
        }
        String nonFinite = firstNonFinite(node, "");
        if (nonFinite != null) {
            throw error(number, text, nonFinite, "a number too large to be finite; every number of a trace is finite");
        }
        return node;
    }

    /** The path of the first number in {@code node} too large to be finite ({@code 1e400}), or null. */
    private static String firstNonFinite(JsonNode node, String path) {
        if (node.isFloatingPointNumber()) {
            return Double.isFinite(node.doubleValue()) ? null : path;
        }
        if (node.isObject()) {
            for (Iterator<Map.Entry<String, JsonNode>> fields = node.fields(); fields.hasNext(); ) {
                Map.Entry<String, JsonNode> field = fields.next();
                if (field.getValue().isContainerNode() || field.getValue().isFloatingPointNumber()) {
                    String found = firstNonFinite(field.getValue(), path.isEmpty() ? field.getKey()
                            : path + "." + field.getKey());
                    if (found != null) {
                        return found;
                    }
                }
            }
        } else if (node.isArray()) {
            for (int i = 0; i < node.size(); i++) {
                JsonNode item = node.get(i);
                if (item.isContainerNode() || item.isFloatingPointNumber()) {
                    String found = firstNonFinite(item, path + "[" + i + "]");
                    if (found != null) {
                        return found;
                    }
                }
            }
        }
        return null;
    }

    /** The next line that is not blank, decoded, or null at the end; refuses one too long or not UTF-8. */
    private String nextText() throws TraceFormatException {
        while (true) {
            int length = readLine();
            if (length < 0) {
                return null;
            }
            number++;
            String text = decode(length);
            if (!text.isBlank()) {
                return text;
            }
        }
    }

    /** Reads the next line's bytes into {@link #bytes}, without its end; its length, or -1 at the end of the file. */
    private int readLine() throws TraceFormatException {
        int length = 0;
        boolean started = false;
        try {
            while (true) {
                if (bufferStart == bufferEnd) {
                    int read = in.read(buffer);
                    if (read < 0) {
                        return started ? withoutReturn(length) : -1;
                    }
                    bufferStart = 0;
                    bufferEnd = read;
                }
                started = true;
                int end = bufferStart;
                while (end < bufferEnd && buffer[end] != '\n') {
                    end++;
                }
                int chunk = end - bufferStart;
                if (length + chunk > MAX_LINE_BYTES) {
                    throw new TraceFormatException(file, number + 1, String.format(Locale.ROOT,
                            "the line is longer than %,d bytes; a trace line has at most that (16 MiB)", MAX_LINE_BYTES));
                }
                if (length + chunk > bytes.length) {
                    bytes = Arrays.copyOf(bytes, Math.min(MAX_LINE_BYTES, Math.max(length + chunk, 2 * bytes.length)));
                }
                System.arraycopy(buffer, bufferStart, bytes, length, chunk);
                length += chunk;
                if (end < bufferEnd) {
                    bufferStart = end + 1;
                    return withoutReturn(length);
                }
                bufferStart = bufferEnd;
            }
        } catch (IOException e) {
            throw new TraceFormatException(file, number + 1, "cannot read: " + e.getMessage());
        }
    }

    /** A line ended by CR LF ends before the CR. */
    private int withoutReturn(int length) {
        return length > 0 && bytes[length - 1] == '\r' ? length - 1 : length;
    }

    /** The line's text; a byte that is not UTF-8 is an error at its column (in characters). */
    private String decode(int length) throws TraceFormatException {
        boolean ascii = true;
        for (int i = 0; i < length && ascii; i++) {
            ascii = bytes[i] >= 0;
        }
        if (ascii) {
            return new String(bytes, 0, length, StandardCharsets.ISO_8859_1);
        }
        ByteBuffer source = ByteBuffer.wrap(bytes, 0, length);
        CharBuffer text = CharBuffer.allocate(length);
        utf8.reset();
        CoderResult result = utf8.decode(source, text, true);
        if (!result.isError()) {
            result = utf8.flush(text);
        }
        if (result.isError()) {
            throw new TraceFormatException(file, number, text.position() + 1, String.format(Locale.ROOT,
                    "not UTF-8 text: byte 0x%02x cannot start or continue a character here",
                    bytes[source.position()] & 0xff));
        }
        return text.flip().toString();
    }

    @Override
    public void close() throws IOException {
        in.close();
    }
}
