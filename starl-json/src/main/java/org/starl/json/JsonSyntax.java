package org.starl.json;

import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.io.JsonEOFException;
import java.util.Locale;

/**
 * What is wrong with a text that is not JSON, in the words of our errors, never the JSON
 * library's (whose messages name its features and internals, e.g. "Feature 'ALLOW_COMMENTS' not
 * enabled"). The description says what stands at the place the reader stopped, read from the
 * text itself; the caller's error gives that place as line and column.
 */
public final class JsonSyntax {
    /** The longest word quoted from the text. */
    private static final int WORD_CHARS = 24;

    private JsonSyntax() {
    }

    /**
     * What is wrong with {@code text} (a whole file, or one line of JSON Lines), which the reader
     * refused with {@code e}; {@code unit} names it in the message ("line", "file"): e.g. {@code "unexpected '#'"},
     * {@code "unexpected word 'StarL' (text in JSON is in double quotes)"}, {@code "the line ends before its JSON value does (was it cut short?)"}.
     */
    public static String describe(JsonProcessingException e, String text, String unit) {
        if (e instanceof JsonEOFException || String.valueOf(e.getOriginalMessage()).startsWith("Unexpected end-of-input")) {
            return "the " + unit + " ends before its JSON value does (was it cut short?)";
        }
        String message = String.valueOf(e.getOriginalMessage());
        if (message.contains("numeric value") || message.startsWith("Non-standard token")) {
            return "a malformed number (JSON numbers are like 12, -0.5 or 1e3; NaN and Infinity are not numbers)";
        }
        if (message.startsWith("Illegal unquoted character")) {
            return "a control character (a tab or a line break) inside a string, where it must be escaped (\\t, \\n)";
        }
        java.util.regex.Matcher duplicate = java.util.regex.Pattern.compile("^Duplicate (?:field|Object property) '(.*)'")
                .matcher(message);
        if (duplicate.find()) {
            return "the key '" + duplicate.group(1) + "' is given twice in one object (which value would count?)";
        }
        if (message.startsWith("Unexpected close marker")) {
            return "a closing bracket that closes nothing";
        }
        String at = at(e.getLocation(), text);
        if (at == null) {
            return "not valid JSON";
        }
        if (message.contains("double-quote to start field name")) {
            return "expected a key in double quotes, found " + at;
        }
        if (message.contains("colon to separate")) {
            return "expected ':' after the key, found " + at;
        }
        if (message.contains("comma to separate")) {
            return "expected ',' or the closing bracket, found " + at;
        }
        return at.startsWith("'") && Character.isLetter(at.charAt(1))
                ? "unexpected word " + at + " (text in JSON is in double quotes)" : "unexpected " + at;
    }

    /** What stands in {@code text} at {@code location}: a word, or one character; null if beyond the text. */
    private static String at(JsonLocation location, String text) {
        if (location == null) {
            return null;
        }
        String line = text;
        int lineNr = location.getLineNr();
        if (lineNr > 1) {
            String[] lines = text.split("\n", -1);
            if (lineNr > lines.length) {
                return null;
            }
            line = lines[lineNr - 1];
        }
        int i = location.getColumnNr() - 1;
        if (i < 0 || i >= line.length()) {
            return null;
        }
        char c = line.charAt(i);
        if (Character.isLetter(c)) {
            int end = i;
            while (end < line.length() && end - i < WORD_CHARS && Character.isLetterOrDigit(line.charAt(end))) {
                end++;
            }
            return "'" + line.substring(i, end) + "'";
        }
        if (c < 0x20) {
            return String.format(Locale.ROOT, "the control character U+%04X", (int) c);
        }
        return "'" + c + "'";
    }
}
