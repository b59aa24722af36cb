package org.starl.cli;

import java.io.PrintWriter;
import picocli.CommandLine;

/**
 * Turns an unexpected exception in a subcommand into a short report and exit code 70,
 * never a bare stack trace: the first frames go to the report so the bug can be filed.
 */
final class InternalErrorHandler implements CommandLine.IExecutionExceptionHandler {
    private static final int FRAMES_SHOWN = 8;

    @Override
    public int handleExecutionException(Exception exception, CommandLine commandLine,
                                        CommandLine.ParseResult parseResult) {
        PrintWriter err = commandLine.getErr();
        err.println("starl: internal error: " + exception);
        StackTraceElement[] frames = exception.getStackTrace();
        for (int i = 0; i < Math.min(FRAMES_SHOWN, frames.length); i++) {
            err.println("    at " + frames[i]);
        }
        err.println("This is a bug in StarL. Please report it with the command line you ran.");
        err.flush();
        return StarlCommand.EXIT_INTERNAL;
    }
}
