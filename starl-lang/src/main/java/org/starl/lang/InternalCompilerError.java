package org.starl.lang;

/**
 * A bug of the compiler, not of the program: a stage failed in a way it should not. Carries
 * the stage, so that the report says where, and the original exception as its cause.
 */
public final class InternalCompilerError extends RuntimeException {
    private static final long serialVersionUID = 1L;
    private final Stage stage;
    private final String sourceName;

    InternalCompilerError(Stage stage, String sourceName, Throwable cause) {
        super("internal error in the " + stage.label() + " stage while compiling " + sourceName + ": " + cause, cause);
        this.stage = stage;
        this.sourceName = sourceName;
    }

    /** The stage that failed. */
    public Stage stage() {
        return stage;
    }

    /** The source being compiled. */
    public String sourceName() {
        return sourceName;
    }
}
