package org.starl.cli;

/**
 * A command cannot go on for a reason the user can act on: its message (which names the file
 * or option at fault) and its exit code under the one rule of {@link StarlCommand}. Thrown from
 * a command's body, it is turned into the message on stderr and the exit code by
 * {@link CommandExceptionHandler}, the same for every command.
 */
abstract class CommandException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    CommandException(String message) {
        super(message);
    }

    CommandException(String message, Throwable cause) {
        super(message, cause);
    }

    /** The exit code of this kind of failure. */
    abstract int exitCode();
}
