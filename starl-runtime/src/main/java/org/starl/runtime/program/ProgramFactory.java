package org.starl.runtime.program;

/**
 * Makes a compiled program for one robot: what loading a compiled jar (or compiling a
 * {@code .starl} file on the fly) gives.
 */
@FunctionalInterface
public interface ProgramFactory {

    /** A new program whose built-ins are {@code ctx}. */
    StarlProgram create(AppContext ctx);

    /**
     * The factory of a compiled program class: a public subclass of {@link StarlProgram} with a
     * public constructor taking an {@link AppContext}.
     *
     * @throws IllegalArgumentException if the class is not such a program
     */
    static ProgramFactory ofClass(Class<?> programClass) {
        if (!StarlProgram.class.isAssignableFrom(programClass)) {
            throw new IllegalArgumentException(programClass.getName() + " is not a StarL program");
        }
        java.lang.reflect.Constructor<?> constructor;
        try {
            constructor = programClass.getConstructor(AppContext.class);
        } catch (NoSuchMethodException e) {
            throw new IllegalArgumentException(programClass.getName() + " has no public constructor taking an AppContext");
        }
        return ctx -> {
            try {
                return (StarlProgram) constructor.newInstance(ctx);
            } catch (java.lang.reflect.InvocationTargetException e) {
                Throwable cause = e.getCause();
                if (cause instanceof RuntimeException runtime) {
                    throw runtime;
                }
                throw new IllegalStateException("the program's initialisation failed: " + cause, cause);
            } catch (ReflectiveOperationException e) {
                throw new IllegalStateException("cannot create " + programClass.getName() + ": " + e, e);
            }
        };
    }
}
