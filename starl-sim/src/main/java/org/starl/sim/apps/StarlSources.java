package org.starl.sim.apps;

import java.io.IOException;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.starl.lang.CompilationResult;
import org.starl.lang.InternalCompilerError;
import org.starl.lang.RejectedSourceException;
import org.starl.lang.StarlCompiler;
import org.starl.lang.diag.Diagnostic;
import org.starl.lang.diag.SourceFile;
import org.starl.runtime.program.ProgramFactory;

/** Compiles a scenario's {@code .starl} apps on the fly, in memory, with the StarL compiler. */
public final class StarlSources implements AppLoader.SourceCompiler {
    private final StarlCompiler compiler = new StarlCompiler();

    @Override
    public ProgramFactory compile(Path source) throws AppException {
        SourceFile file;
        try {
            file = StarlCompiler.read(source);
        } catch (NoSuchFileException e) {
            throw new AppException(source + ": no such file");
        } catch (RejectedSourceException e) {
            throw new AppException(e.diagnostic().headline());
        } catch (IOException e) {
            throw new AppException(source + ": cannot read: " + e.getMessage());
        }
        List<Diagnostic> reported = new ArrayList<>();
        CompilationResult result;
        try {
            result = compiler.compile(file, reported::add);
        } catch (InternalCompilerError e) {
            throw new AppException(source + ": internal error of the compiler in the " + e.stage().label()
                    + " stage (" + e.getCause() + "); this is a bug in StarL, please report it with the program");
        }
        if (!result.succeeded()) {
            StringBuilder message = new StringBuilder();
            for (Diagnostic diagnostic : reported) {
                message.append(message.length() == 0 ? "" : "\n").append(diagnostic.format());
            }
            if (result.unreportedCount() > 0) {
                message.append("\nand ").append(result.unreportedCount()).append(" more not shown");
            }
            throw new AppException(message.toString());
        }
        return ProgramFactory.ofClass(result.loadProgram(StarlSources.class.getClassLoader()));
    }
}
