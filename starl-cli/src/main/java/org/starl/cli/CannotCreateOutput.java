package org.starl.cli;

import java.io.IOException;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * An output (a file or a directory of files) cannot be created or written: exit code 73
 * (sysexits' EX_CANTCREAT), for every command alike. Every command makes the missing parent
 * directories of an output it writes with {@link #parentsOf} and the directory of outputs with
 * {@link #directory}, so all commands treat a missing directory the same way: they make it.
 */
final class CannotCreateOutput extends CommandException {
    private static final long serialVersionUID = 1L;

    CannotCreateOutput(String message, Throwable cause) {
        super(message, cause);
    }

    CannotCreateOutput(String message) {
        super(message);
    }

    @Override
    int exitCode() {
        return StarlCommand.EXIT_CANNOT_CREATE;
    }

    /**
     * Makes the missing parent directories of the output file {@code file} and returns it.
     *
     * @throws CannotCreateOutput naming the file if they cannot be made, or if {@code file} is a directory
     */
    static Path parentsOf(Path file) {
        if (Files.isDirectory(file)) {
            throw new CannotCreateOutput(file + ": a directory, not a file that can be written");
        }
        Path parent = file.toAbsolutePath().getParent();
        if (parent != null) {
            make(parent, file);
        }
        return file;
    }

    /**
     * Makes the output directory {@code dir} (and its missing parents) and returns it.
     *
     * @throws CannotCreateOutput naming the directory if it cannot be made
     */
    static Path directory(Path dir) {
        make(dir.toAbsolutePath(), dir);
        return dir;
    }

    /** A write of {@code output} that failed after it began. */
    static CannotCreateOutput writing(Path output, IOException e) {
        return new CannotCreateOutput("cannot write " + output + ": " + reason(e), e);
    }

    private static void make(Path dir, Path output) {
        try {
            Files.createDirectories(dir);
        } catch (FileAlreadyExistsException e) {
            throw new CannotCreateOutput("cannot create " + output + ": " + e.getFile() + " is a file, not a directory", e);
        } catch (IOException e) {
            throw new CannotCreateOutput("cannot create " + output + ": " + reason(e), e);
        }
    }

    /** What went wrong, in words: the JDK's messages of file errors are often only the path. */
    private static String reason(IOException e) {
        if (e instanceof java.nio.file.AccessDeniedException denied) {
            return "permission denied" + (denied.getFile() == null ? "" : " (" + denied.getFile() + ")");
        }
        if (e instanceof java.nio.file.NoSuchFileException missing) {
            return "no such directory (" + missing.getFile() + ")";
        }
        if (e instanceof java.nio.file.NotDirectoryException notDir) {
            return notDir.getFile() + " is not a directory";
        }
        if (e instanceof java.nio.file.FileSystemException fs && fs.getReason() != null) {
            return fs.getReason();
        }
        return String.valueOf(e.getMessage());
    }
}
