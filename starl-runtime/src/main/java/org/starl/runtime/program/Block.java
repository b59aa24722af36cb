package org.starl.runtime.program;

import java.util.function.BooleanSupplier;

/**
 * One guarded-command block of a program: a name, a guard ({@code pre}) and an effect
 * ({@code eff}). An {@code atomic} block's effect runs while this robot holds the group-wide
 * lock for the block.
 */
public record Block(String name, BooleanSupplier guard, Runnable effect, boolean atomic) {

    /** An ordinary block. */
    public static Block of(String name, BooleanSupplier guard, Runnable effect) {
        return new Block(name, guard, effect, false);
    }
}
