package org.starl.cli;

import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;

/**
 * Recognizes the plain command lines of {@code starl compile}, so that they run without picocli:
 * building picocli's command line costs a compile some 0.1 s of its 0.6 s (docs/reference/cli.md,
 * "Start-up"). A plain line is one source and the options {@code -o}/{@code --output},
 * {@code --emit-java} and {@code --debug}, each at most once, with their values as separate words
 * or after {@code =} for the long names. Anything else, help, a version, a mistake or a form
 * picocli reads in a way of its own (an {@code @}file, {@code --}, a value that starts with
 * {@code -}), is not recognized and goes to picocli's {@link CompileCommand}, the one definition
 * of the command's options; so a line this recognizes means to it what it means to picocli
 * ({@code PlainCompileLineTest} holds the two to the same output for the same words).
 */
final class PlainCompileLine {
    private static final String OUTPUT_SHORT = "-o";
    private static final String OUTPUT = "--output";
    private static final String EMIT_JAVA = "--emit-java";
    private static final String DEBUG = "--debug";

    private PlainCompileLine() {
    }

    /** The request of {@code words} (what follows {@code compile}), if they are a plain command line. */
    static Optional<CompileRequest> recognize(List<String> words) {
        String source = null;
        String output = null;
        String emitJava = null;
        boolean debug = false;
        for (int i = 0; i < words.size(); i++) {
            String word = words.get(i);
            if (word.isEmpty() || word.startsWith("@")) {
                return Optional.empty();
            }
            if (!word.startsWith("-")) {
                if (source != null) {
                    return Optional.empty();
                }
                source = word;
                continue;
            }
            if (word.equals(DEBUG)) {
                if (debug) {
                    return Optional.empty();
                }
                debug = true;
                continue;
            }
            String name = word;
            String value;
            int equals = word.indexOf('=');
            if (equals > 0 && word.startsWith("--")) {
                name = word.substring(0, equals);
                value = word.substring(equals + 1);
            } else if (i + 1 < words.size()) {
                value = words.get(++i);
            } else {
                return Optional.empty();
            }
            if (value.isEmpty() || value.startsWith("-") || value.startsWith("@")) {
                return Optional.empty();
            }
            if (name.equals(OUTPUT_SHORT) || name.equals(OUTPUT)) {
                if (output != null) {
                    return Optional.empty();
                }
                output = value;
            } else if (name.equals(EMIT_JAVA)) {
                if (emitJava != null) {
                    return Optional.empty();
                }
                emitJava = value;
            } else {
                return Optional.empty();
            }
        }
        if (source == null) {
            return Optional.empty();
        }
        try {
            return Optional.of(new CompileRequest(Path.of(source), output == null ? null : Path.of(output),
                    emitJava == null ? null : Path.of(emitJava), debug));
        } catch (InvalidPathException e) {
            // picocli says which value it could not take.
            return Optional.empty();
        }
    }
}
