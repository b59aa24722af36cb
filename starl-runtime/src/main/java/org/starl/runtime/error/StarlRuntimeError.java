package org.starl.runtime.error;

/**
 * An error of the StarL program at run time (an index out of range, a write to another
 * robot's {@code sharedsw} slot). It stops that robot's program with its message in the log
 * and the trace; the robot itself is brought to a safe stop.
 */
public final class StarlRuntimeError extends RuntimeException {
    private static final long serialVersionUID = 1L;

    /** An error with a message a StarL programmer understands. */
    public StarlRuntimeError(String message) {
        super(message);
    }
}
