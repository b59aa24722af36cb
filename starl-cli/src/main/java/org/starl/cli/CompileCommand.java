package org.starl.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import org.starl.lang.CompilationResult;
import org.starl.lang.InternalCompilerError;
import org.starl.lang.RejectedSourceException;
import org.starl.lang.StarlCompiler;
import org.starl.lang.diag.Diagnostic;
import org.starl.lang.diag.DiagnosticListener;
import org.starl.lang.diag.SourceFile;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code starl compile APP.starl [-o APP.jar] [--emit-java DIR]}: compiles a program to a
 * runnable jar. Exit codes: 0 compiled, 64 usage error, 65 the program has errors (or is not
 * UTF-8), 66 the source does not exist or cannot be read, 70 internal error (a bug of the
 * compiler), 73 the jar or the Java cannot be written. Missing directories of the outputs are made.
 */
@Command(name = "compile", mixinStandardHelpOptions = true, exitCodeOnInvalidInput = StarlCommand.EXIT_USAGE,
        description = {"Compile a StarL program to a runnable jar (by default beside the source: app.starl -> app.jar).",
            "Errors are printed as file:line:column: error[CODE]: message, with the line and a caret."},
        footerHeading = "%nExamples:%n",
        footer = {"  starl compile apps/patrol/patrol.starl",
            "  starl compile formation.starl -o out/formation.jar --emit-java out/java"},
        exitCodeListHeading = "%nExit codes:%n",
        exitCodeList = {"0:compiled (warnings may have been printed)",
            "64:usage error: a bad option",
            "65:the program has errors, is not UTF-8 text or is larger than a source may be; no jar is written",
            "66:the source does not exist or cannot be read",
            "70:internal error: a bug of the compiler (--debug shows the stack trace), or too little memory to compile",
            "73:the jar or the Java cannot be written"})
final class CompileCommand implements Callable<Integer> {

    /** What runs the compiler; tests substitute one that fails. */
    @FunctionalInterface
    interface Compiler {
        CompilationResult compile(SourceFile source, DiagnosticListener listener);
    }

    private final Compiler compiler;

    /** The command with the real compiler. */
    CompileCommand() {
        this(new StarlCompiler()::compile);
    }

    CompileCommand(Compiler compiler) {
        this.compiler = compiler;
    }

    @Parameters(index = "0", paramLabel = "APP.starl", description = "the program to compile")
    private Path source;

    @Option(names = {"-o", "--output"}, paramLabel = "APP.jar", description = "where to write the jar (default: beside the source)")
    private Path output;

    @Option(names = "--emit-java", paramLabel = "DIR", description = "also write the generated Java source under DIR")
    private Path emitJava;

    @Option(names = "--debug", description = "on an internal error, print the full stack trace")
    private boolean debug;

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() {
        return compile(new CompileRequest(source, output, emitJava, debug), spec.qualifiedName(),
                spec.commandLine().getOut(), spec.commandLine().getErr());
    }

    /**
     * Does what {@code request} asks, printing on {@code out} and {@code err} as the command
     * {@code name} ({@code starl compile}, {@code starlc}); returns the exit code.
     *
     * @throws CommandException if an input cannot be read or an output cannot be written
     */
    int compile(CompileRequest request, String name, PrintWriter out, PrintWriter err) {
        Path source = request.source();
        SourceFile file;
        try {
            file = StarlCompiler.read(MissingInputFile.check(source));
        } catch (NoSuchFileException e) {
            throw MissingInputFile.gone(source);
        } catch (RejectedSourceException e) {
            // Too large, or not UTF-8: located like any error of the program.
            Diagnostic refusal = e.diagnostic();
            err.println(refusal.source().text().isEmpty() ? refusal.headline() : refusal.format());
            err.println("1 error in " + source + "; no jar was written.");
            err.flush();
            return StarlCommand.EXIT_BAD_INPUT;
        } catch (IOException e) {
            throw MissingInputFile.unreadable(source, e);
        }
        Path jar = request.output() != null ? request.output() : defaultJar(source);
        CompilationResult result;
        try {
            result = compiler.compile(file, diagnostic -> err.println(diagnostic.format()));
        } catch (InternalCompilerError e) {
            return internal(err, name, request, e.stage().label(), e.getCause());
        } catch (OutOfMemoryError e) {
            // Not a bug of the compiler nor of the program: this JVM's heap is too small for it.
            err.println(name + ": the program " + source + " is too large to compile in this JVM's memory (-Xmx"
                    + Runtime.getRuntime().maxMemory() / (1024 * 1024) + "m); run java with a larger -Xmx"
                    + " (bin/starl passes STARL_JAVA_OPTS to it).");
            err.flush();
            return StarlCommand.EXIT_INTERNAL;
        } catch (RuntimeException | StackOverflowError e) {
            return internal(err, name, request, "compile", e);
        }
        if (result.unreportedCount() > 0) {
            err.println("and " + result.unreportedCount() + " more not shown: the compiler reports the first "
                    + result.diagnostics().size() + ".");
        }
        if (!result.succeeded()) {
            long errors = result.errorCount();
            err.println(errors + (errors == 1 ? " error" : " errors") + " in " + source + "; no jar was written.");
            err.flush();
            return StarlCommand.EXIT_BAD_INPUT;
        }
        Path emitJava = request.emitJava();
        if (emitJava != null) {
            try {
                Path written = result.writeJava(CannotCreateOutput.directory(emitJava));
                out.println(name + ": wrote " + written);
            } catch (IOException e) {
                throw CannotCreateOutput.writing(emitJava, e);
            }
        }
        try {
            result.writeJar(CannotCreateOutput.parentsOf(jar));
        } catch (IOException e) {
            throw CannotCreateOutput.writing(jar, e);
        }
        long warnings = result.diagnostics().stream().filter(d -> !d.isError()).count();
        out.println(name + ": wrote " + jar + " (" + result.java().orElseThrow().qualifiedName() + ")"
                + (warnings == 0 ? "" : ", " + warnings + (warnings == 1 ? " warning" : " warnings")));
        out.flush();
        return 0;
    }

    private static Path defaultJar(Path source) {
        String name = source.getFileName().toString();
        String base = name.endsWith(".starl") ? name.substring(0, name.length() - ".starl".length()) : name;
        return source.resolveSibling(base + ".jar");
    }

    /** The one-paragraph report of a compiler bug; the stack trace only with --debug. */
    private static int internal(PrintWriter err, String name, CompileRequest request, String stage, Throwable cause) {
        boolean debug = request.debug();
        err.println(name + ": internal error in the " + stage + " stage while compiling " + request.source() + ": " + cause
                + ". This is a bug in the StarL compiler, not in your program; please report it together with the"
                + " program." + (debug ? "" : " Run again with --debug to see the stack trace."));
        if (debug) {
            StringWriter trace = new StringWriter();
            cause.printStackTrace(new PrintWriter(trace));
            err.print(trace);
        }
        err.flush();
        return StarlCommand.EXIT_INTERNAL;
    }
}
