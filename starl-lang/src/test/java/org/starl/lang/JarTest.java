package org.starl.lang;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.net.URL;
import java.net.URLClassLoader;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.jar.JarFile;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.starl.lang.diag.SourceFile;
import org.starl.runtime.program.Block;
import org.starl.runtime.program.StarlProgram;

/** The jar: the program's classes alone, a manifest naming the class, the same bytes for the same source. */
class JarTest {
    @TempDir
    Path dir;

    private static CompilationResult compileFormation() throws IOException {
        SourceFile source = StarlCompiler.read(GoldenFiles.root().resolve("valid/formation.starl"));
        return new StarlCompiler().compile(new SourceFile("formation.starl", source.text()), d -> { });
    }

    @Test
    void theJarRunsOnTheRuntimeAloneAndItsManifestNamesTheProgram() throws Exception {
        Path jar = dir.resolve("formation.jar");
        compileFormation().writeJar(jar);
        String programClass;
        try (JarFile file = new JarFile(jar.toFile())) {
            programClass = file.getManifest().getMainAttributes().getValue(StarlProgram.MANIFEST_ATTRIBUTE);
            assertThat(file.stream().map(e -> e.getName()).filter(n -> n.endsWith(".class")))
                    .allMatch(n -> n.startsWith("org/starl/apps/Formation"));
        }
        assertThat(programClass).isEqualTo("org.starl.apps.Formation");
        // A loader that sees this jar and, through its parent, starl-runtime: nothing else is needed.
        try (URLClassLoader loader = new URLClassLoader(new URL[] {jar.toUri().toURL()},
                StarlProgram.class.getClassLoader())) {
            Class<? extends StarlProgram> type = Class.forName(programClass, true, loader).asSubclass(StarlProgram.class);
            Robots group = new Robots(type, 1, List.of());
            assertThat(group.robot(0).program.name()).isEqualTo("formation");
            assertThat(group.robot(0).program.blocks()).extracting(Block::name)
                    .containsExactly("initialize", "update", "wait");
        }
    }

    @Test
    void theSameSourceGivesTheSameJar() throws IOException {
        byte[] first = compileFormation().jar().orElseThrow();
        byte[] second = compileFormation().jar().orElseThrow();
        assertThat(second).isEqualTo(first);
        Path jar = dir.resolve("f.jar");
        compileFormation().writeJar(jar);
        assertThat(Files.readAllBytes(jar)).isEqualTo(first);
    }

    @Test
    void aProgramWithErrorsHasNoJarNorJava() {
        CompilationResult result = new StarlCompiler().compile(new SourceFile("bad.starl", "x: Int = y\n"), d -> { });
        assertThat(result.succeeded()).isFalse();
        assertThat(result.lastStage()).isEqualTo(Stage.CHECK);
        assertThat(result.jar()).isEmpty();
        assertThat(result.java()).isEmpty();
    }
}
