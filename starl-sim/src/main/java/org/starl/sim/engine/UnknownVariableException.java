package org.starl.sim.engine;

/**
 * A variable asked to be recorded is not one of the run's programs: the message names it and
 * lists the variables the programs have.
 */
public final class UnknownVariableException extends IllegalArgumentException {
    private static final long serialVersionUID = 1L;

    UnknownVariableException(String message) {
        super(message);
    }
}
