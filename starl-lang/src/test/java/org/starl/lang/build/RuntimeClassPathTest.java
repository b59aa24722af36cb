package org.starl.lang.build;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import java.util.jar.JarEntry;
import java.util.jar.JarOutputStream;
import java.util.stream.Stream;
import java.util.zip.ZipEntry;
import java.util.zip.ZipFile;
import javax.tools.JavaFileObject;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** What javac sees of a jar or directory: the runtime's class files, nothing else in it. */
class RuntimeClassPathTest {
    private static final String PROGRAM = "org/starl/runtime/program/StarlProgram.class";
    private static final String LISTS = "org/starl/runtime/util/Lists.class";

    @TempDir
    Path dir;

    @Test
    void aJarShowsTheRuntimesClassFilesAlone() throws IOException {
        Path jar = dir.resolve("shaded.jar");
        try (JarOutputStream out = new JarOutputStream(Files.newOutputStream(jar))) {
            for (String entry : List.of(PROGRAM, LISTS, "org/starl/runtimeish/Other.class", "com/example/Other.class",
                    "org/starl/runtime/readme.txt")) {
                out.putNextEntry(new JarEntry(entry));
                out.write(bytesOf(entry.endsWith("Other.class") || entry.endsWith(".txt") ? LISTS : entry));
                out.closeEntry();
            }
        }
        RuntimeClassPath classes = RuntimeClassPath.at(jar);
        assertThat(names(classes.list("org.starl.runtime", true)))
                .containsExactly("org.starl.runtime.program.StarlProgram", "org.starl.runtime.util.Lists");
        assertThat(names(classes.list("org.starl.runtime", false))).isEmpty();
        assertThat(names(classes.list("org.starl.runtime.program", false)))
                .containsExactly("org.starl.runtime.program.StarlProgram");
        assertThat(classes.list("com.example", true)).isEmpty();
        assertThat(classes.list("org.starl.runtimeish", true)).isEmpty();
        JavaFileObject program = classes.list("org.starl.runtime.program", false).get(0);
        try (InputStream in = program.openInputStream()) {
            assertThat(in.readAllBytes()).isEqualTo(bytesOf(PROGRAM));
        }
        assertThat(program.isNameCompatible("StarlProgram", JavaFileObject.Kind.CLASS)).isTrue();
    }

    @Test
    void aJarWithTheRuntimesIndexIsReadByItsIndexNotByItsEntries() throws IOException {
        Path jar = dir.resolve("indexed.jar");
        try (JarOutputStream out = new JarOutputStream(Files.newOutputStream(jar))) {
            for (String entry : List.of(PROGRAM, LISTS)) {
                out.putNextEntry(new JarEntry(entry));
                out.write(bytesOf(entry));
                out.closeEntry();
            }
            // The index names one of the two, and lines that are no class file of the runtime.
            out.putNextEntry(new JarEntry(RuntimeClassPath.CLASS_INDEX));
            out.write(String.join("\n", PROGRAM, "com/example/Other.class", "org/starl/runtime/readme.txt", "")
                    .getBytes(StandardCharsets.UTF_8));
            out.closeEntry();
        }
        RuntimeClassPath classes = RuntimeClassPath.at(jar);
        assertThat(names(classes.list("org.starl.runtime", true))).containsExactly("org.starl.runtime.program.StarlProgram");
        try (InputStream in = classes.list("org.starl.runtime.program", false).get(0).openInputStream()) {
            assertThat(in.readAllBytes()).isEqualTo(bytesOf(PROGRAM));
        }
    }

    @Test
    void theRuntimesBuildIndexesEveryClassFileOfTheRuntime() throws IOException {
        Path runtime = RuntimeClassPath.runtimeLocation();
        Set<String> classFiles = new TreeSet<>();
        List<String> indexed;
        if (Files.isDirectory(runtime)) {
            try (Stream<Path> files = Files.walk(runtime.resolve("org/starl/runtime"))) {
                files.filter(Files::isRegularFile).forEach(file -> classFiles.add(runtime.relativize(file).toString()
                        .replace(file.getFileSystem().getSeparator(), "/")));
            }
            indexed = Files.readAllLines(runtime.resolve(RuntimeClassPath.CLASS_INDEX), StandardCharsets.UTF_8);
        } else {
            try (ZipFile jar = new ZipFile(runtime.toFile())) {
                jar.stream().map(ZipEntry::getName)
                        .filter(name -> name.startsWith("org/starl/runtime/") && !name.endsWith("/"))
                        .forEach(classFiles::add);
                try (InputStream in = jar.getInputStream(jar.getEntry(RuntimeClassPath.CLASS_INDEX))) {
                    indexed = new String(in.readAllBytes(), StandardCharsets.UTF_8).lines().toList();
                }
            }
        }
        assertThat(classFiles).isNotEmpty().allMatch(name -> name.endsWith(".class"));
        assertThat(indexed).containsExactlyElementsOf(classFiles);
    }

    @Test
    void aClassesDirectoryShowsTheRuntimesClassFilesAlone() throws IOException {
        for (String entry : List.of(PROGRAM, "com/example/Other.class")) {
            Path file = dir.resolve(entry);
            Files.createDirectories(file.getParent());
            try (OutputStream out = Files.newOutputStream(file)) {
                out.write(bytesOf(PROGRAM));
            }
        }
        RuntimeClassPath classes = RuntimeClassPath.at(dir);
        assertThat(names(classes.list("org", true))).containsExactly("org.starl.runtime.program.StarlProgram");
        assertThat(classes.list("com.example", true)).isEmpty();
    }

    @Test
    void inThisJvmTheyAreWhereTheRuntimeWasLoadedFrom() {
        assertThat(RuntimeClassPath.ofThisJvm().location()).isEqualTo(RuntimeClassPath.runtimeLocation());
        assertThat(names(RuntimeClassPath.ofThisJvm().list("org.starl.runtime.program", false)))
                .contains("org.starl.runtime.program.StarlProgram");
    }

    private static List<String> names(List<JavaFileObject> files) {
        return files.stream().map(RuntimeClassPath::binaryName).toList();
    }

    private static byte[] bytesOf(String entry) throws IOException {
        try (InputStream in = RuntimeClassPathTest.class.getClassLoader().getResourceAsStream(entry)) {
            return in.readAllBytes();
        }
    }
}
