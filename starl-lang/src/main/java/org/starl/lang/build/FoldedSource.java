package org.starl.lang.build;

import org.starl.lang.gen.GeneratedJava;
import org.starl.lang.gen.LineMap;

/**
 * The generated source as javac is given it. javac writes no line numbers past line 65,535
 * of a source (a class file holds 16 bits of them), and a large program's Java is longer than
 * that, so such a source is folded first: each run of Java lines that came from one StarL line
 * (or from none) becomes one line, and the whole-line comments are left out. The code is the
 * same; only its lines are fewer, so that every statement of the program keeps a line number.
 * A source of up to 65,535 lines is compiled as it is. (Should javac reject a folded source,
 * which would be a bug of the generator, the lines of its report are the folded ones.)
 */
final class FoldedSource {
    private FoldedSource() {
    }

    /** {@code java}, or its folded form if it has more lines than a class file can number. */
    static GeneratedJava forJavac(GeneratedJava java) {
        LineMap lines = java.starlLines();
        if (lines.javaLines() <= StarlLineNumbers.MAX_LINE) {
            return java;
        }
        String[] source = java.source().split("\n", -1);
        StringBuilder folded = new StringBuilder(java.source().length());
        int[] foldedLines = new int[lines.javaLines() + 1];
        int count = 0;
        for (int i = 0; i < source.length; i++) {
            String line = source[i].strip();
            if (line.isEmpty() || line.startsWith("//")) {
                // A comment would swallow what is joined after it; an empty line says nothing.
                continue;
            }
            int starl = lines.starlLine(i + 1);
            if (count == 0 || foldedLines[count - 1] != starl) {
                if (count > 0) {
                    folded.append('\n');
                }
                foldedLines[count++] = starl;
            } else {
                folded.append(' ');
            }
            folded.append(line);
        }
        folded.append('\n');
        int[] table = new int[count];
        System.arraycopy(foldedLines, 0, table, 0, count);
        return new GeneratedJava(java.packageName(), java.className(), folded.toString(), LineMap.of(table));
    }
}
