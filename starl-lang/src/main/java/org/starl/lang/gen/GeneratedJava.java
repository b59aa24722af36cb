package org.starl.lang.gen;

/**
 * The Java source a program compiles to: one public class, and the StarL line each of its
 * lines came from.
 */
public record GeneratedJava(String packageName, String className, String source, LineMap starlLines) {

    /** The class's fully qualified name, e.g. {@code org.starl.apps.Formation}. */
    public String qualifiedName() {
        return packageName.isEmpty() ? className : packageName + "." + className;
    }

    /** The path of the source file relative to a source root, e.g. {@code org/starl/apps/Formation.java}. */
    public String relativePath() {
        return qualifiedName().replace('.', '/') + ".java";
    }
}
