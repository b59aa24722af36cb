package org.starl.lang.build;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.io.UncheckedIOException;
import java.net.URI;
import java.net.URISyntaxException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.Enumeration;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.stream.Stream;
import java.util.zip.ZipEntry;
import java.util.zip.ZipFile;
import javax.tools.JavaFileObject;
import javax.tools.SimpleJavaFileObject;
import org.starl.runtime.program.StarlProgram;

/**
 * The class path that javac compiles generated code against: the class files of
 * {@code org.starl.runtime} and its subpackages, the one library generated code may use,
 * read from where {@link StarlProgram} was loaded (the runtime's jar, the shaded CLI jar or a
 * classes directory).
 *
 * <p>Why not javac's own {@code -classpath}: in the CLI that is the shaded {@code starl.jar},
 * some 20,000 entries of which generated code needs a few hundred, and javac opened it as a zip
 * file system of its own, reading its whole central directory again on every compilation. Here
 * the runtime's entries are found once per JVM, from the index its build writes into its jar, and
 * read through {@link ZipFile}, which shares the directory the class loader has already read; and
 * generated code cannot link to anything but the runtime.
 */
final class RuntimeClassPath {
    /** The runtime's package, as a path prefix of its class files. */
    private static final String RUNTIME_PREFIX = "org/starl/runtime/";
    /** The index of the runtime's class files that its build writes (starl-runtime/src/build/RuntimeClassIndex.java). */
    static final String CLASS_INDEX = "META-INF/starl/runtime-classes.txt";

    private static volatile RuntimeClassPath loaded;

    /** Where the class files are: a jar or a directory. */
    private final Path location;
    /** The jar, open for the life of the JVM; null for a directory. */
    private final ZipFile jar;
    /** Class file names (relative paths with '/') by package name, in name order. */
    private final Map<String, List<String>> classFilesByPackage;

    private RuntimeClassPath(Path location, ZipFile jar, Map<String, List<String>> classFilesByPackage) {
        this.location = location;
        this.jar = jar;
        this.classFilesByPackage = classFilesByPackage;
    }

    /**
     * The runtime's class files in this JVM, listed on first use; null if where the runtime was
     * loaded from is not a jar or a directory of this file system (javac then gets the JVM's own
     * class path).
     */
    static RuntimeClassPath ofThisJvm() {
        RuntimeClassPath found = loaded;
        if (found == null) {
            Path where = runtimeLocation();
            if (where == null) {
                return null;
            }
            found = at(where);
            loaded = found;
        }
        return found;
    }

    /** Where starl-runtime's classes were loaded from, or null if that is not a local path. */
    static Path runtimeLocation() {
        try {
            URI uri = StarlProgram.class.getProtectionDomain().getCodeSource().getLocation().toURI();
            return Path.of(uri);
        } catch (URISyntaxException | NullPointerException | IllegalArgumentException
                 | java.nio.file.FileSystemNotFoundException e) {
            return null;
        }
    }

    /** The runtime's class files in the jar or classes directory {@code location}. */
    static RuntimeClassPath at(Path location) {
        try {
            if (Files.isDirectory(location)) {
                return new RuntimeClassPath(location, null, indexDirectory(location));
            }
            ZipFile jar = new ZipFile(location.toFile());
            return new RuntimeClassPath(location, jar, indexJar(jar));
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read the StarL runtime's classes in " + location, e);
        }
    }

    /** The jar or directory the classes are read from. */
    Path location() {
        return location;
    }

    /** The class files of package {@code packageName} (and of its subpackages if {@code recurse}). */
    List<JavaFileObject> list(String packageName, boolean recurse) {
        List<JavaFileObject> files = new ArrayList<>();
        String prefix = packageName + ".";
        classFilesByPackage.forEach((name, entries) -> {
            if (name.equals(packageName) || (recurse && name.startsWith(prefix))) {
                entries.forEach(entry -> files.add(new ClassFile(entry)));
            }
        });
        return files;
    }

    /** The binary name of {@code file} if it is one of these class files, else null. */
    static String binaryName(JavaFileObject file) {
        return file instanceof ClassFile classFile ? classFile.binaryName() : null;
    }

    /**
     * The runtime's class files in {@code jar}: from the index that the runtime's build puts in
     * its jar ({@value #CLASS_INDEX}), which the shaded CLI jar keeps; in a jar without one, by
     * listing every entry. Listing the CLI jar's 20,000 entries takes some 16 to 30 ms of a cold
     * start, on the critical path of every {@code starl compile}.
     */
    private static Map<String, List<String>> indexJar(ZipFile jar) throws IOException {
        Map<String, List<String>> index = new TreeMap<>();
        ZipEntry listed = jar.getEntry(CLASS_INDEX);
        if (listed != null) {
            try (BufferedReader lines = new BufferedReader(new InputStreamReader(jar.getInputStream(listed),
                    StandardCharsets.UTF_8))) {
                lines.lines().forEach(entry -> add(index, entry));
            }
            return seal(index);
        }
        Enumeration<? extends ZipEntry> entries = jar.entries();
        while (entries.hasMoreElements()) {
            ZipEntry entry = entries.nextElement();
            add(index, entry.getName());
        }
        return seal(index);
    }

    private static Map<String, List<String>> indexDirectory(Path root) throws IOException {
        Map<String, List<String>> index = new TreeMap<>();
        Path runtime = root.resolve(RUNTIME_PREFIX);
        if (Files.isDirectory(runtime)) {
            try (Stream<Path> files = Files.walk(runtime)) {
                files.filter(Files::isRegularFile)
                        .forEach(file -> add(index, root.relativize(file).toString().replace(file.getFileSystem()
                                .getSeparator(), "/")));
            }
        }
        return seal(index);
    }

    private static void add(Map<String, List<String>> index, String entry) {
        if (entry.startsWith(RUNTIME_PREFIX) && entry.endsWith(".class") && !entry.endsWith("module-info.class")) {
            int slash = entry.lastIndexOf('/');
            index.computeIfAbsent(entry.substring(0, slash).replace('/', '.'), name -> new ArrayList<>()).add(entry);
        }
    }

    private static Map<String, List<String>> seal(Map<String, List<String>> index) {
        index.values().forEach(Collections::sort);
        index.replaceAll((name, entries) -> Collections.unmodifiableList(entries));
        return Collections.unmodifiableMap(index);
    }

    /** One class file of the runtime, read when javac asks for it. */
    private final class ClassFile extends SimpleJavaFileObject {
        private final String entry;

        ClassFile(String entry) {
            super(URI.create("starl-runtime:///" + entry), Kind.CLASS);
            this.entry = entry;
        }

        String binaryName() {
            return entry.substring(0, entry.length() - ".class".length()).replace('/', '.');
        }

        @Override
        public InputStream openInputStream() throws IOException {
            if (jar == null) {
                return Files.newInputStream(location.resolve(entry));
            }
            ZipEntry found = jar.getEntry(entry);
            if (found == null) {
                throw new IOException(entry + " is no longer in " + location);
            }
            return jar.getInputStream(found);
        }

        @Override
        public String toString() {
            return location + "(" + entry + ")";
        }
    }
}
