package org.starl.runtime.dsm;

/**
 * A {@code sharedmw} variable: one value that every robot reads and writes; the write with the
 * highest (hybrid logical timestamp, writer id) wins everywhere.
 *
 * @param <T> the Java type of the value (see {@link ValueType})
 */
public interface MwVariable<T> {

    /** The variable's name in the program. */
    String name();

    /** This robot's copy. Never blocks. */
    T get();

    /** Writes the variable. Visible locally at once; sent when the effect ends. */
    void set(T value);
}
