package org.starl.sim.apps;

/** An app that cannot be loaded: the message names the file and says why. */
public final class AppException extends Exception {
    private static final long serialVersionUID = 1L;

    /** An error in words a user understands, naming the file. */
    public AppException(String message) {
        super(message);
    }
}
