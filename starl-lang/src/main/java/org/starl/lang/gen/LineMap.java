package org.starl.lang.gen;

import java.util.Arrays;

/**
 * Which StarL source line each line of a generated Java source came from: the line of the
 * StarL statement (or guard, or initialiser) whose code it holds, or 0 for code the generator
 * makes up (method headers, the listing of blocks). The build stage writes these lines into
 * the class files in place of the Java ones, so that a stack trace of a program names its
 * StarL lines.
 */
public final class LineMap {
    private final int[] starlLines;

    private LineMap(int[] starlLines) {
        this.starlLines = starlLines;
    }

    /** The map whose Java line {@code i + 1} came from StarL line {@code starlLines[i]}. */
    public static LineMap of(int[] starlLines) {
        return new LineMap(starlLines.clone());
    }

    /** The StarL line that Java line {@code javaLine} (1-based) came from; 0 if none or past the end. */
    public int starlLine(int javaLine) {
        return javaLine >= 1 && javaLine <= starlLines.length ? starlLines[javaLine - 1] : 0;
    }

    /** How many Java lines the map covers. */
    public int javaLines() {
        return starlLines.length;
    }

    @Override
    public boolean equals(Object other) {
        return other instanceof LineMap map && Arrays.equals(starlLines, map.starlLines);
    }

    @Override
    public int hashCode() {
        return Arrays.hashCode(starlLines);
    }
}
