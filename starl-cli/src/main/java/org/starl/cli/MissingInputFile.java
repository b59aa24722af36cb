package org.starl.cli;

import java.nio.file.Files;
import java.nio.file.Path;

/**
 * A file named on the command line to be read does not exist, is a directory, or cannot be
 * read: exit code 66 (sysexits' EX_NOINPUT), for every command alike. Every command checks its
 * input files with {@link #check} before it reads them.
 */
final class MissingInputFile extends CommandException {
    private static final long serialVersionUID = 1L;

    private MissingInputFile(String message) {
        super(message);
    }

    @Override
    int exitCode() {
        return StarlCommand.EXIT_NO_INPUT;
    }

    /**
     * Returns {@code file} if it is a readable file.
     *
     * @param what how the message names it, e.g. {@code "--robot"}, or "" for a positional argument
     * @throws MissingInputFile naming the file if it is missing, a directory or unreadable
     */
    static Path check(Path file, String what) {
        String named = (what.isEmpty() ? "" : what + " ") + file;
        if (!Files.exists(file)) {
            throw new MissingInputFile(named + ": no such file");
        }
        if (Files.isDirectory(file)) {
            throw new MissingInputFile(named + ": a directory, not a file");
        }
        if (!Files.isReadable(file)) {
            throw new MissingInputFile(named + ": cannot be read (permission denied)");
        }
        return file;
    }

    /** {@code file} went missing after it was checked (it was removed meanwhile). */
    static MissingInputFile gone(Path file) {
        return new MissingInputFile(file + ": no such file");
    }

    /** {@code file} exists but reading it failed. */
    static MissingInputFile unreadable(Path file, java.io.IOException e) {
        return new MissingInputFile(file + ": cannot be read ("
                + (e instanceof java.nio.file.AccessDeniedException ? "permission denied" : e.getMessage()) + ")");
    }

    /** {@link #check(Path, String)} of a positional argument. */
    static Path check(Path file) {
        return check(file, "");
    }
}
