package org.starl.lang;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.function.Supplier;
import org.starl.lang.ast.Program;
import org.starl.lang.build.JarPackager;
import org.starl.lang.build.StarlLineNumbers;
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
     * Reads a {@code .starl} file as UTF-8 (a leading byte-order mark is dropped), to be
     * reported under the path as given.
     *
     * @throws RejectedSourceException if the file has more than
     *         {@value org.starl.lang.syntax.Limits#MAX_SOURCE_BYTES} bytes (refused before it is read)
     *         or is not UTF-8 text (the diagnostic locates the first malformed bytes)
     * @throws IOException             if the file cannot be read
     */
    public static SourceFile read(Path path) throws IOException {
        return SourceReader.read(path);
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
     * stage that reported an error (resolve and check count as one: the names and the types
     * of a program are checked in one run), or after {@code last}. It runs on a thread of its own with
     * a large stack, so that deep nesting within the limits compiles whatever the caller's
     * stack; {@code listener} is called on that thread while the caller waits.
     */
    public CompilationResult run(SourceFile source, DiagnosticListener listener, Stage last) {
        return CompilerThread.run(() -> runHere(source, listener, last));
    }

    private CompilationResult runHere(SourceFile source, DiagnosticListener listener, Stage last) {
        List<Diagnostic> diagnostics = new ArrayList<>();
        Reporter reporter = new Reporter(source, diagnostic -> {
            diagnostics.add(diagnostic);
            listener.report(diagnostic);
        });
        Program program = stage(Stage.PARSE, source, () -> org.starl.lang.syntax.Parsing.parse(reporter));
        if (program == null || reporter.hasErrors()) {
            return result(diagnostics, reporter, Stage.PARSE, false, null, null, null);
        }
        Analysis analysis = stage(Stage.RESOLVE, source, () -> Resolver.resolve(program, reporter));
        if (last == Stage.RESOLVE) {
            return result(diagnostics, reporter, Stage.RESOLVE, !reporter.hasErrors(), null, null, null);
        }
        // The checker runs after name errors too, so that one run reports the type errors with
        // them: a name left unresolved has the error type, which silences what follows from it.
        stage(Stage.CHECK, source, () -> Checker.check(analysis, reporter));
        if (reporter.hasErrors() || last == Stage.CHECK) {
            return result(diagnostics, reporter, Stage.CHECK, !reporter.hasErrors(), null, null, null);
        }
        GeneratedJava java = stage(Stage.GENERATE, source, () -> JavaGenerator.generate(analysis, reporter, packageName));
        if (reporter.hasErrors() || last == Stage.GENERATE) {
            return result(diagnostics, reporter, Stage.GENERATE, !reporter.hasErrors(),
                    reporter.hasErrors() ? null : java, null, null);
        }
        // The class files tell the StarL lines, so that a run-time error can name its line.
        Map<String, byte[]> classes = stage(Stage.JAVAC, source, () -> StarlLineNumbers.compile(java, fileName(source)));
        if (last == Stage.JAVAC) {
            return result(diagnostics, reporter, Stage.JAVAC, true, java, classes, null);
        }
        byte[] jar = stage(Stage.JAR, source, () -> JarPackager.pack(classes, java.qualifiedName(), fileName(source)));
        return result(diagnostics, reporter, Stage.JAR, true, java, classes, jar);
    }

    private static CompilationResult result(List<Diagnostic> diagnostics, Reporter reporter, Stage stage,
                                            boolean succeeded, GeneratedJava java, Map<String, byte[]> classes,
                                            byte[] jar) {
        return new CompilationResult(diagnostics, reporter.errorCount(), reporter.unreportedCount(), stage,
                succeeded, java, classes, jar);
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
