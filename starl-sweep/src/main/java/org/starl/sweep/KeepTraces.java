package org.starl.sweep;

/** Which runs' traces a sweep keeps in {@code DIR/traces}. */
public enum KeepTraces {
    /** Every run's. */
    all,
    /** Those of runs that missed their goal, violated a property or stopped on a run-time error (the default). */
    failed,
    /** None. */
    none
}
