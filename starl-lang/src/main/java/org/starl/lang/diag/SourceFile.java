package org.starl.lang.diag;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

/**
 * A StarL source text and the name it is reported under ({@code formation.starl}).
 * Knows where its lines start, to print the line a diagnostic points into.
 */
public final class SourceFile {
    private final String name;
    private final String text;
    private int[] lineStarts;

    /** A source named {@code name} (a file name or path as the user gave it) holding {@code text}. */
    public SourceFile(String name, String text) {
        this.name = Objects.requireNonNull(name, "name");
        this.text = Objects.requireNonNull(text, "text");
    }

    /** The name diagnostics use. */
    public String name() {
        return name;
    }

    /** The whole text. */
    public String text() {
        return text;
    }

    /** The program's name: the file name without directories and without {@code .starl}. */
    public String programName() {
        String base = name.replace('\\', '/');
        base = base.substring(base.lastIndexOf('/') + 1);
        return base.endsWith(".starl") ? base.substring(0, base.length() - ".starl".length()) : base;
    }

    /** The text of line {@code line} (1-based) without its line break; empty past the end. */
    public String line(int line) {
        int[] starts = lineStarts();
        if (line < 1 || line > starts.length) {
            return "";
        }
        int start = starts[line - 1];
        int end = line < starts.length ? starts[line] : text.length();
        while (end > start && (text.charAt(end - 1) == '\n' || text.charAt(end - 1) == '\r')) {
            end--;
        }
        return text.substring(start, end);
    }

    private int[] lineStarts() {
        if (lineStarts == null) {
            List<Integer> starts = new ArrayList<>();
            starts.add(0);
            for (int i = 0; i < text.length(); i++) {
                char c = text.charAt(i);
                if (c == '\n' || (c == '\r' && (i + 1 == text.length() || text.charAt(i + 1) != '\n'))) {
                    starts.add(i + 1);
                }
            }
            lineStarts = starts.stream().mapToInt(Integer::intValue).toArray();
        }
        return lineStarts;
    }
}
