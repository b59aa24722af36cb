package org.starl.cli;

import java.io.PrintWriter;
import picocli.CommandLine;

/**
 * The one place where an exception out of a command becomes its exit code: a
 * {@link CommandException} (a missing input file, an output that cannot be made) is its message
 * on stderr, prefixed by the command ({@code starl sim: examples/x.json: no such file}), and its
 * code; anything else is a bug: a short report and exit code 70, never a bare stack trace (the
 * first frames go to the report so the bug can be filed).
 */
final class CommandExceptionHandler implements CommandLine.IExecutionExceptionHandler {
    private static final int FRAMES_SHOWN = 8;

    @Override
    public int handleExecutionException(Exception exception, CommandLine commandLine,
                                        CommandLine.ParseResult parseResult) {
        return report(exception, commandLine.getCommandSpec().qualifiedName(), commandLine.getErr());
    }

    /**
     * Reports {@code exception}, thrown by the command {@code name} ({@code starl sim}), on
     * {@code err}, and returns the exit code: for commands run without picocli too.
     */
    static int report(Exception exception, String name, PrintWriter err) {
        if (exception instanceof CommandException failure) {
            err.println(name + ": " + failure.getMessage());
            err.flush();
            return failure.exitCode();
        }
        err.println(name + ": internal error: " + exception);
        StackTraceElement[] frames = exception.getStackTrace();
        for (int i = 0; i < Math.min(FRAMES_SHOWN, frames.length); i++) {
            err.println("    at " + frames[i]);
        }
        err.println("This is a bug in StarL. Please report it with the command line you ran.");
        err.flush();
        return StarlCommand.EXIT_INTERNAL;
    }
}
