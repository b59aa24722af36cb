package org.starl.json;

import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonStreamContext;
import com.fasterxml.jackson.core.JsonToken;
import java.io.IOException;
import java.util.ArrayDeque;
import java.util.Deque;

/**
 * The path of the current value of a streaming JSON parse, spelled as errors name it:
 * {@code robots[1].platform}, {@code world.obstacles[0].points[2]}. Feed it every token, in order.
 */
public final class JsonKeyPath {
    /** A key (a String; "" before an object's first key) or an index into an array (an int[1], counted up). */
    private final Deque<Object> steps = new ArrayDeque<>();
    /** The container a value just opened: entered when the next token comes, so its own path stays current until then. */
    private JsonToken opened;

    /**
     * Moves past {@code token}, the current token of {@code parser}. Returns true if it starts a
     * value (a scalar, an object or an array), whose path {@link #toString()} then gives; false for
     * a key or the end of a container.
     *
     * @throws IOException if the parser cannot give the key's name
     */
    public boolean advance(JsonToken token, JsonParser parser) throws IOException {
        if (opened != null) {
            steps.addLast(opened == JsonToken.START_OBJECT ? "" : new int[] {-1});
            opened = null;
        }
        switch (token) {
            case FIELD_NAME -> {
                steps.removeLast();
                steps.addLast(parser.currentName());
                return false;
            }
            case END_OBJECT, END_ARRAY -> {
                steps.removeLast();
                return false;
            }
            default -> {
                if (!steps.isEmpty() && steps.peekLast() instanceof int[] index) {
                    index[0]++;
                }
                if (token == JsonToken.START_OBJECT || token == JsonToken.START_ARRAY) {
                    opened = token;
                }
                return true;
            }
        }
    }

    /** The index of the current value in the array that holds it, or -1 if no array holds it. */
    public int index() {
        return !steps.isEmpty() && steps.peekLast() instanceof int[] index ? index[0] : -1;
    }

    /** How many containers hold the current value (0 for the document's own value). */
    public int depth() {
        return steps.size();
    }

    /**
     * The path of the array or object that holds the current value, with its indices as
     * {@code []}: {@code world.obstacles[].points}.
     */
    public String enclosingPattern() {
        StringBuilder text = new StringBuilder();
        int i = 0;
        for (Object step : steps) {
            if (++i == steps.size()) {
                break;
            }
            append(text, step, true);
        }
        return text.toString();
    }

    /** The current value's path, e.g. {@code robots[1].platform}; "" for the document's own value. */
    @Override
    public String toString() {
        StringBuilder text = new StringBuilder();
        for (Object step : steps) {
            append(text, step, false);
        }
        return text.toString();
    }

    /**
     * The path of the value a parser's {@code context} is at: its key in an object, its index in an
     * array, and so on up to the document; "" for the document (or a null context).
     */
    public static String of(JsonStreamContext context) {
        Deque<Object> steps = new ArrayDeque<>();
        for (JsonStreamContext c = context; c != null && !c.inRoot(); c = c.getParent()) {
            // A container not yet at an element (just opened) adds nothing to the path.
            if (c.inArray() && c.getEntryCount() > 0) {
                steps.addFirst(new int[] {c.getCurrentIndex()});
            } else if (c.inObject() && c.getCurrentName() != null) {
                steps.addFirst(c.getCurrentName());
            }
        }
        StringBuilder text = new StringBuilder();
        for (Object step : steps) {
            append(text, step, false);
        }
        return text.toString();
    }

    private static void append(StringBuilder text, Object step, boolean pattern) {
        if (step instanceof int[] index) {
            text.append('[');
            if (!pattern) {
                text.append(index[0]);
            }
            text.append(']');
        } else if (!step.toString().isEmpty()) {
            text.append(text.length() == 0 ? "" : ".").append(step);
        }
    }
}
