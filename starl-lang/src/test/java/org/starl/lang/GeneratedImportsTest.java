package org.starl.lang;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Collectors;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.starl.lang.diag.SourceFile;

/**
 * Generated program code depends on the runtime alone (docs/architecture.md): the Java source
 * of every app in {@code apps/} imports only {@code java.*} and {@code org.starl.runtime..}.
 */
class GeneratedImportsTest {
    private static final Path APPS = Path.of("..", "apps");
    private static final Pattern IMPORT = Pattern.compile("^import\\s+(?:static\\s+)?([\\w.]+?)(?:\\.\\*)?;\\s*$");

    /** The names an emitted source imports, from its {@code import} lines, static ones included. */
    static List<String> importsOf(String source) {
        List<String> imports = new ArrayList<>();
        for (String line : source.split("\n", -1)) {
            if (line.startsWith("import")) {
                Matcher match = IMPORT.matcher(line);
                assertThat(match.matches()).as("an import line: %s", line).isTrue();
                imports.add(match.group(1));
            }
        }
        return imports;
    }

    static boolean isAllowed(String imported) {
        return imported.startsWith("java.") || imported.startsWith("org.starl.runtime.");
    }

    private static List<Path> apps() throws IOException {
        try (Stream<Path> files = Files.walk(APPS)) {
            return files.filter(p -> p.toString().endsWith(".starl")).sorted().collect(Collectors.toList());
        }
    }

    @Test
    void everyAppsJavaImportsOnlyJavaAndTheRuntime() throws IOException {
        List<Path> apps = apps();
        assertThat(apps).as("the apps in %s", APPS).hasSizeGreaterThanOrEqualTo(8);
        for (Path app : apps) {
            StringBuilder errors = new StringBuilder();
            CompilationResult result = new StarlCompiler().generateJava(
                    new SourceFile(app.getFileName().toString(), Files.readString(app)),
                    d -> errors.append(d.format()).append('\n'));
            assertThat(result.java()).as("%s has Java:\n%s", app, errors).isPresent();
            List<String> imports = importsOf(result.java().orElseThrow().source());
            assertThat(imports).as("%s imports the program's base class", app)
                    .contains("org.starl.runtime.program.StarlProgram");
            assertThat(imports).as("imports of the Java of %s", app).allMatch(GeneratedImportsTest::isAllowed);
        }
    }

    @Test
    void theCheckRejectsAnImportFromAnotherModule() {
        String source = "package org.starl.apps;\n\nimport static org.starl.runtime.program.Builtins.*;\n\n"
                + "import java.util.List;\nimport org.starl.lang.StarlCompiler;\nimport javax.swing.JFrame;\n\n"
                + "public final class P {\n}\n";
        List<String> imports = importsOf(source);
        assertThat(imports).containsExactly("org.starl.runtime.program.Builtins", "java.util.List",
                "org.starl.lang.StarlCompiler", "javax.swing.JFrame");
        assertThat(imports).filteredOn(i -> !isAllowed(i))
                .containsExactly("org.starl.lang.StarlCompiler", "javax.swing.JFrame");
    }
}
