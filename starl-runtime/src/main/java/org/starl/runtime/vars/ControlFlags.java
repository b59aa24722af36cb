package org.starl.runtime.vars;

/** The controller's three flags at one moment. */
public record ControlFlags(boolean active, boolean done, boolean failed) {

    /** Before any {@code doReachAvoid}: nothing attempted, nothing reached, nothing failed. */
    public static final ControlFlags IDLE = new ControlFlags(false, false, false);

    /** Right after a {@code doReachAvoid} call: attempting progress. */
    public static final ControlFlags STARTED = new ControlFlags(true, false, false);

    /** The target was reached. */
    public static final ControlFlags DONE = new ControlFlags(false, true, false);

    /** The unsafe set was entered. */
    public static final ControlFlags FAILED = new ControlFlags(false, false, true);

    /** The planner found no safe path and gave up. */
    public static final ControlFlags GAVE_UP = IDLE;
}
