package org.starl.lang;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.EnumSet;
import java.util.List;
import java.util.Set;
import java.util.stream.Stream;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestFactory;
import org.starl.lang.diag.Diagnostic;
import org.starl.lang.diag.DiagnosticCode;
import org.starl.lang.diag.SourceFile;

/**
 * The golden files. {@code invalid/*.starl} carry their expected diagnostics in comments on
 * the lines they concern ({@code // expect error[N01]: 'x' is not declared}); the compiler must
 * report exactly those, code and message. {@code valid/*.starl} must compile without errors to the Java in the
 * {@code .java} file beside them, which compiles with javac.
 *
 * <p>To regenerate the expected Java after a deliberate change of the generator:
 * {@code mvn -B -q test -pl starl-lang -am -Dtest=GoldenTest -Dsurefire.failIfNoSpecifiedTests=false
 * -Dstarl.golden.update=true}, then
 * review the diff.
 */
class GoldenTest {
    private static final StarlCompiler COMPILER = new StarlCompiler();

    @TestFactory
    Stream<DynamicTest> invalidProgramsReportExactlyTheirExpectedDiagnostics() {
        return GoldenFiles.starlFiles("invalid").stream().map(path -> DynamicTest.dynamicTest(
                path.getFileName().toString(), () -> checkInvalid(path)));
    }

    private static void checkInvalid(Path path) throws IOException {
        List<Diagnostic> diagnostics = diagnosticsOf(path);
        // Read leniently: a file that is not UTF-8 still says what it expects.
        List<GoldenFiles.Expected> expected = GoldenFiles.expectations(
                new String(Files.readAllBytes(path), StandardCharsets.UTF_8));
        List<GoldenFiles.Expected> actual = diagnostics.stream()
                .map(d -> new GoldenFiles.Expected(d.line(), d.severity().label(), d.code().code(), d.message()))
                .toList();
        assertThat(expected).as("%s has no '// expect' comment", path.getFileName()).isNotEmpty();
        assertThat(actual).as("diagnostics of %s", path.getFileName()).containsExactlyInAnyOrderElementsOf(expected);
        assertThat(diagnostics).allSatisfy(d -> {
            assertThat(d.line()).isPositive();
            assertThat(d.column()).isPositive();
        });
    }

    /** What the compiler says of a golden file: the reason it refuses to read it, or the diagnostics of its front end. */
    private static List<Diagnostic> diagnosticsOf(Path path) throws IOException {
        SourceFile source;
        try {
            source = StarlCompiler.read(path);
        } catch (RejectedSourceException e) {
            return List.of(e.diagnostic());
        }
        return COMPILER.generateJava(new SourceFile(path.getFileName().toString(), source.text()), d -> { })
                .diagnostics();
    }

    /** A file over the size limit has no place among the golden files; LengthLimitsTest makes one on the fly. */
    private static final Set<DiagnosticCode> COVERED_ELSEWHERE = EnumSet.of(DiagnosticCode.SOURCE_TOO_LARGE);

    @Test
    void theInvalidCasesCoverEveryDiagnosticOfTheCatalogue() throws IOException {
        Set<DiagnosticCode> seen = EnumSet.copyOf(COVERED_ELSEWHERE);
        List<Path> files = GoldenFiles.starlFiles("invalid");
        for (Path path : files) {
            diagnosticsOf(path).forEach(d -> seen.add(d.code()));
        }
        assertThat(files).hasSizeGreaterThanOrEqualTo(40);
        assertThat(EnumSet.complementOf(EnumSet.copyOf(seen))).as("codes without an invalid case").isEmpty();
    }

    @TestFactory
    Stream<DynamicTest> validProgramsGenerateTheExpectedJava() {
        return GoldenFiles.starlFiles("valid").stream().map(path -> DynamicTest.dynamicTest(
                path.getFileName().toString(), () -> checkValid(path)));
    }

    private static void checkValid(Path path) throws IOException {
        SourceFile source = StarlCompiler.read(path);
        CompilationResult result = COMPILER.compile(new SourceFile(path.getFileName().toString(), source.text()),
                d -> { });
        assertThat(result.errors()).as("errors in %s", path.getFileName()).isEmpty();
        assertThat(result.succeeded()).isTrue();
        String java = result.java().orElseThrow().source();
        Path expectedFile = path.resolveSibling(path.getFileName().toString().replace(".starl", ".java"));
        if (GoldenFiles.updating()) {
            Files.writeString(expectedFile, java);
        }
        assertThat(expectedFile).as("expected Java of %s (regenerate with -Dstarl.golden.update=true)",
                path.getFileName()).exists();
        assertThat(java).isEqualTo(Files.readString(expectedFile));
        assertThat(result.classes()).containsKey(result.java().orElseThrow().qualifiedName());
    }

    /** Prints what the compiler says about the invalid cases; handy when writing a new one. */
    public static void main(String[] args) throws IOException {
        for (Path path : GoldenFiles.starlFiles(args.length > 0 ? args[0] : "invalid")) {
            for (Diagnostic d : diagnosticsOf(path)) {
                System.out.println(d.headline());
            }
        }
    }
}
