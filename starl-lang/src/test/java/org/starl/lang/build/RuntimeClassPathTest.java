package org.starl.lang.build;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.jar.JarEntry;
import java.util.jar.JarOutputStream;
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
