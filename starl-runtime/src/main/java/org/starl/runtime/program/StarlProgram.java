package org.starl.runtime.program;

import java.util.List;

/**
 * What {@code starl compile} emits: a StarL program as a set of guarded-command blocks over
 * its variables. A compiled class extends this one, declares its variables as fields
 * initialised in its constructor from the {@link AppContext} it is given (the field of a
 * StarL variable {@code x} is named {@code x_}), and lists its blocks. The {@link ProgramExecutor} runs it.
 *
 * <p>A compiled program class has a public constructor taking an {@link AppContext}; the
 * jar's manifest names the class in the attribute {@value #MANIFEST_ATTRIBUTE}.
 */
public abstract class StarlProgram {

    /** The manifest attribute of a compiled jar that names its program class. */
    public static final String MANIFEST_ATTRIBUTE = "StarL-Program";

    /** The built-ins: ids, time, position, inputs, obstacles, motion, flags, log, random, shared memory. */
    protected final AppContext ctx;

    /** A program over the built-ins of {@code ctx}. */
    protected StarlProgram(AppContext ctx) {
        this.ctx = ctx;
    }

    /** The program's name, as written in its source file (without {@code .starl}). */
    public abstract String name();

    /** The blocks, in source order. Called once, after construction. */
    public abstract List<Block> blocks();

    /**
     * True if the program calls {@code leader()} or {@code barrier(k)}: the runtime then starts
     * the coordination services (heartbeats and barrier reports), which it also does for any
     * program with atomic blocks. Compiled programs that need them override this.
     */
    public boolean usesCoordination() {
        return false;
    }
}
