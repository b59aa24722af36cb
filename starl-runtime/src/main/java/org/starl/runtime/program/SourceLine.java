package org.starl.runtime.program;

/**
 * Where in its StarL source a program failed, read from the error's stack trace. The
 * compiler writes StarL lines and the {@code .starl} file into the class files of a program
 * in place of the Java ones, so the innermost frame of the program's classes (the program
 * class or one nested in it) names the StarL line whose code was running: the statement of
 * the effect, or of the function it called, that failed. Nothing is looked up until an error
 * is reported.
 */
final class SourceLine {
    private static final String STARL_SUFFIX = ".starl";

    private SourceLine() {
    }

    /**
     * The place {@code error} happened in the program of class {@code program}, as
     * {@code boom.starl:17}; null if no frame of the program tells a StarL line (a program
     * written in Java, or code the compiler made up).
     */
    static String of(Throwable error, Class<?> program) {
        String name = program.getName();
        String nestedPrefix = name + "$";
        for (StackTraceElement frame : error.getStackTrace()) {
            String className = frame.getClassName();
            if (!className.equals(name) && !className.startsWith(nestedPrefix)) {
                continue;
            }
            String file = frame.getFileName();
            if (file != null && file.endsWith(STARL_SUFFIX) && frame.getLineNumber() > 0) {
                return file + ":" + frame.getLineNumber();
            }
        }
        return null;
    }
}
