import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;

/**
 * Build step of starl-runtime (run by the build, in the source-file mode of {@code java}, after
 * the classes are compiled): writes {@code META-INF/starl/runtime-classes.txt} into the classes
 * directory, the paths of the runtime's class files, one a line, sorted. The compiler reads it
 * to find the runtime's classes in a jar without listing every entry of the jar (some 20,000 in
 * the command-line tool's, read again at every start).
 *
 * <p>{@code java RuntimeClassIndex.java CLASSES_DIRECTORY}
 */
public final class RuntimeClassIndex {
    /** Where the index lies in the classes directory and the jar; the compiler reads the same name. */
    static final String INDEX = "META-INF/starl/runtime-classes.txt";
    private static final String RUNTIME = "org/starl/runtime";

    private RuntimeClassIndex() {
    }

    public static void main(String[] args) throws IOException {
        if (args.length != 1) {
            System.err.println("usage: java RuntimeClassIndex.java CLASSES_DIRECTORY");
            System.exit(64);
        }
        Path classes = Path.of(args[0]);
        List<String> entries;
        try (Stream<Path> files = Files.walk(classes.resolve(RUNTIME))) {
            entries = files.filter(Files::isRegularFile)
                    .map(file -> classes.relativize(file).toString().replace(file.getFileSystem().getSeparator(), "/"))
                    .filter(entry -> entry.endsWith(".class"))
                    .sorted()
                    .toList();
        }
        Path index = classes.resolve(INDEX);
        Files.createDirectories(index.getParent());
        Files.write(index, entries, StandardCharsets.UTF_8);
    }
}
