package org.starl.runtime.dsm;

import java.util.List;

/**
 * A {@code sharedsw} variable: one slot per robot, indexed by robot id. Every robot reads
 * every slot; robot i writes only slot i.
 *
 * @param <T> the Java type of a slot's value (see {@link ValueType})
 */
public interface SwVariable<T> {

    /** The variable's name in the program. */
    String name();

    /** This robot's copy of slot {@code slot}. */
    T get(long slot);

    /**
     * Writes this robot's own slot. Visible locally at once; sent when the effect ends.
     *
     * @throws org.starl.runtime.error.StarlRuntimeError if {@code slot} is another robot's,
     *         or out of range
     */
    void set(long slot, T value);

    /** The whole variable as a list of numBots() values, a snapshot of this robot's copies. */
    List<T> snapshot();
}
