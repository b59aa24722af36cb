package org.starl.lang;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.net.URISyntaxException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;

/** The golden files under {@code src/test/resources/golden} and what they expect. */
final class GoldenFiles {
    /**
     * {@code // expect error[N01]: message} (several may follow one another on a line), or
     * {@code // expect@+1 error[S04]: ...} for a line nearby that cannot hold a comment.
     */
    private static final Pattern EXPECT = Pattern.compile(
            "//\\s*expect(?:@([+-]\\d+))? (error|warning)\\[([A-Z]\\d\\d)\\]: (.*?)(?=\\s*//\\s*expect|$)");

    private GoldenFiles() {
    }

    /** One expected diagnostic: its line, severity label, code and message. */
    record Expected(int line, String severity, String code, String message) {
        @Override
        public String toString() {
            return line + ": " + severity + "[" + code + "]: " + message;
        }
    }

    /** The golden directory in the source tree (to update) or, failing that, on the class path. */
    static Path root() {
        String configured = System.getProperty("starl.golden.dir");
        if (configured != null && !configured.isBlank() && Files.isDirectory(Path.of(configured))) {
            return Path.of(configured);
        }
        try {
            return Path.of(GoldenFiles.class.getResource("/golden").toURI());
        } catch (URISyntaxException e) {
            throw new IllegalStateException(e);
        }
    }

    static boolean updating() {
        return Boolean.getBoolean("starl.golden.update");
    }

    static List<Path> starlFiles(String dir) {
        try (Stream<Path> files = Files.list(root().resolve(dir))) {
            return files.filter(p -> p.toString().endsWith(".starl")).sorted().toList();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** The {@code // expect error[..]: ...} comments of a source, with the lines they stand on. */
    static List<Expected> expectations(String text) {
        List<Expected> expected = new ArrayList<>();
        String[] lines = text.split("\n", -1);
        for (int i = 0; i < lines.length; i++) {
            Matcher matcher = EXPECT.matcher(lines[i]);
            while (matcher.find()) {
                int offset = matcher.group(1) == null ? 0 : Integer.parseInt(matcher.group(1));
                expected.add(new Expected(i + 1 + offset, matcher.group(2), matcher.group(3), matcher.group(4).strip()));
            }
        }
        return expected;
    }
}
