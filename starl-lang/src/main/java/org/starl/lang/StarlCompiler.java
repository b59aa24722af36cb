package org.starl.lang;

import java.io.IOException;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.function.Supplier;
import org.starl.lang.ast.Program;
import org.starl.lang.build.InMemoryJavac;
import org.starl.lang.build.JarPackager;
import org.starl.lang.check.Analysis;
import org.starl.lang.check.Checker;
import org.starl.lang.check.Resolver;
import org.starl.lang.diag.Diagnostic;
import org.starl.lang.diag.DiagnosticListener;
import org.starl.lang.diag.Reporter;
import org.starl.lang.diag.SourceFile;
import org.starl.lang.gen.GeneratedJava;
import org.starl.lang.gen.JavaGenerator;

/**
 * The StarL compiler as a library: what {@code starl compile} runs and what the simulator
 * calls to compile a scenario's program on the fly.
 *
 * <pre>{@code
 * CompilationResult result = new StarlCompiler().compile(StarlCompiler.read(path), d -> System.err.println(d.format()));
 * if (result.succeeded()) {
 *     result.writeJar(jarPath);                       // or: result.loadProgram(parentLoader)
 * }
 * }</pre>
 *
 * Errors in the program are diagnostics in the result, never exceptions; an exception
 * ({@link InternalCompilerError}) means a bug of the compiler and names the failing stage.
 * A compiler holds no state between compilations and may be shared.
 */
public final class StarlCompiler {
    /** The package of generated program classes. */
    public static final String DEFAULT_PACKAGE = "org.starl.apps";

    private final String packageName;

    /** A compiler that puts programs in {@value #DEFAULT_PACKAGE}. */
    public StarlCompiler() {
        this(DEFAULT_PACKAGE);
    }

    /** A compiler that puts programs in {@code packageName}. */
    public StarlCompiler(String packageName) {
        this.packageName = packageName;
    }

    /**
     * Reads a {@code .starl} file as UTF-8, to be reported under the path as given.
     *
     * @throws CharacterCodingException if the file is not UTF-8
     */
    public static SourceFile read(Path path) throws IOException {
        byte[] bytes = Files.readAllBytes(path);
        String text = StandardCharsets.UTF_8.newDecoder()
                .onMalformedInput(CodingErrorAction.REPORT)
                .onUnmappableCharacter(CodingErrorAction.REPORT)
                .decode(java.nio.ByteBuffer.wrap(bytes)).toString();
        if (text.startsWith("\uFEFF")) {
            text = text.substring(1);
        }
        return new SourceFile(path.toString(), text);
    }

    /** All stages, to a jar. */
    public CompilationResult compile(SourceFile source, DiagnosticListener listener) {
        return run(source, listener, Stage.JAR);
    }

    /** The front end only: parse, resolve, check and generate Java; no javac, no jar. */
    public CompilationResult generateJava(SourceFile source, DiagnosticListener listener) {
        return run(source, listener, Stage.GENERATE);
    }

    /**
     * The pipeline: parse -> resolve -> check -> generate -> javac -> jar, stopping after a
     * stage that reported an error, or after {@code last}.
     */
    public CompilationResult run(SourceFile source, DiagnosticListener listener, Stage last) {
        List<Diagnostic> diagnostics = new ArrayList<>();
        Reporter reporter = new Reporter(source, diagnostic -> {
            diagnostics.add(diagnostic);
            listener.report(diagnostic);
        });
        Program program = stage(Stage.PARSE, source, () -> org.starl.lang.syntax.Parsing.parse(reporter));
        if (program == null || reporter.hasErrors()) {
            return new CompilationResult(diagnostics, Stage.PARSE, false, null, null, null);
        }
        Analysis analysis = stage(Stage.RESOLVE, source, () -> Resolver.resolve(program, reporter));
        if (reporter.hasErrors()) {
            return new CompilationResult(diagnostics, Stage.RESOLVE, false, null, null, null);
        }
        stage(Stage.CHECK, source, () -> Checker.check(analysis, reporter));
        if (reporter.hasErrors() || last == Stage.CHECK) {
            return new CompilationResult(diagnostics, Stage.CHECK, !reporter.hasErrors(), null, null, null);
        }
        GeneratedJava java = stage(Stage.GENERATE, source, () -> JavaGenerator.generate(analysis, reporter, packageName));
        if (reporter.hasErrors() || last == Stage.GENERATE) {
            return new CompilationResult(diagnostics, Stage.GENERATE, !reporter.hasErrors(),
                    reporter.hasErrors() ? null : java, null, null);
        }
        Map<String, byte[]> classes = stage(Stage.JAVAC, source, () -> InMemoryJavac.compile(java));
        if (last == Stage.JAVAC) {
            return new CompilationResult(diagnostics, Stage.JAVAC, true, java, classes, null);
        }
        byte[] jar = stage(Stage.JAR, source, () -> JarPackager.pack(classes, java.qualifiedName(), fileName(source)));
        return new CompilationResult(diagnostics, Stage.JAR, true, java, classes, jar);
    }

    private static <T> T stage(Stage stage, SourceFile source, Supplier<T> work) {
        try {
            return work.get();
        } catch (RuntimeException | StackOverflowError e) {
            throw new InternalCompilerError(stage, source.name(), e);
        }
    }

    private static String fileName(SourceFile source) {
        String name = source.name().replace('\\', '/');
        return name.substring(name.lastIndexOf('/') + 1);
    }
}
