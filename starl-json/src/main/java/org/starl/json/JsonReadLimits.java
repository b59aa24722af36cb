package org.starl.json;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonStreamContext;
import com.fasterxml.jackson.core.StreamReadConstraints;
import com.fasterxml.jackson.core.exc.StreamConstraintsException;
import java.util.Locale;

/**
 * The limits the JSON reader enforces while it reads, before it builds anything (Jackson's
 * {@link StreamReadConstraints}), and their violations in the words of our errors rather than
 * the library's.
 *
 * @param maxDepth how deep arrays and objects may nest
 * @param maxStringChars the longest string value, characters
 * @param maxNumberChars the longest number, characters
 * @param maxKeyChars the longest key, characters
 * @param maxTokens the most tokens (values, keys and the ends of arrays and objects) of one text
 */
public record JsonReadLimits(int maxDepth, int maxStringChars, int maxNumberChars, int maxKeyChars, long maxTokens) {

    /** A factory whose parsers enforce these limits; give it to the one mapper that reads the format. */
    public JsonFactory newFactory() {
        return JsonFactory.builder().streamReadConstraints(StreamReadConstraints.builder()
                .maxNestingDepth(maxDepth)
                .maxStringLength(maxStringChars)
                .maxNumberLength(maxNumberChars)
                .maxNameLength(maxKeyChars)
                .maxTokenCount(maxTokens)
                .build()).build();
    }

    /** What a value nesting deeper than allowed is: {@code "nests deeper than 32 levels"}. */
    public String tooDeep() {
        return String.format(Locale.ROOT, "nests deeper than %,d levels", maxDepth);
    }

    /** What a string longer than allowed is. */
    public String stringTooLong() {
        return String.format(Locale.ROOT, "a string longer than %,d characters", maxStringChars);
    }

    /** A limit passed: where the parser stopped, the path of the value there, and what the limit is, in words. */
    public record Violation(JsonLocation location, String keyPath, String message) {
    }

    /**
     * Where and how {@code parser}, of {@link #newFactory()}, passed a limit when it threw {@code e}.
     * Jackson names the limit only by the accessor of its constraints in its message, and gives no
     * location: the parser's own state says where it stopped. It reads a key and its value at once,
     * so its context, not the tokens it returned, names the value.
     */
    public Violation describe(StreamConstraintsException e, JsonParser parser) {
        String message = String.valueOf(e.getOriginalMessage());
        JsonStreamContext context = parser.getParsingContext();
        if (message.contains("getMaxNestingDepth")) {
            // The context is the container too deep; the token location is its opening bracket.
            return new Violation(parser.currentTokenLocation(), JsonKeyPath.of(context), tooDeep());
        }
        if (message.contains("getMaxStringLength")) {
            return new Violation(parser.currentTokenLocation(), JsonKeyPath.of(context), stringTooLong());
        }
        if (message.contains("getMaxNumberLength")) {
            return new Violation(parser.currentTokenLocation(), JsonKeyPath.of(context),
                    String.format(Locale.ROOT, "a number longer than %,d characters", maxNumberChars));
        }
        if (message.contains("getMaxNameLength")) {
            // The key was not read: the context still names the one before; the object holds the long one.
            return new Violation(parser.currentLocation(), JsonKeyPath.of(context.getParent()),
                    String.format(Locale.ROOT, "a key longer than %,d characters", maxKeyChars));
        }
        if (message.contains("getMaxTokenCount")) {
            return new Violation(parser.currentLocation(), JsonKeyPath.of(context), String.format(Locale.ROOT,
                    "more than %,d tokens (values, keys and ends of arrays and objects)", maxTokens));
        }
        return new Violation(parser.currentLocation(), JsonKeyPath.of(context), "beyond a limit of the JSON reader");
    }
}
