package org.starl.lang;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.lang.reflect.InvocationTargetException;
import java.net.URL;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Collections;
import java.util.Enumeration;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.starl.lang.diag.Diagnostic;
import org.starl.lang.gen.GeneratedJava;
import org.starl.runtime.program.AppContext;
import org.starl.runtime.program.StarlProgram;

/**
 * What a run of the compiler produced: every diagnostic, the stage it stopped after, and
 * as far as it got, the generated Java, the class files and the jar.
 */
public final class CompilationResult {
    private final List<Diagnostic> diagnostics;
    private final int errorCount;
    private final int unreportedCount;
    private final Stage lastStage;
    private final boolean succeeded;
    private final GeneratedJava java;
    private final Map<String, byte[]> classes;
    private final byte[] jar;

    CompilationResult(List<Diagnostic> diagnostics, int errorCount, int unreportedCount, Stage lastStage,
                      boolean succeeded, GeneratedJava java, Map<String, byte[]> classes, byte[] jar) {
        this.diagnostics = List.copyOf(diagnostics);
        this.errorCount = errorCount;
        this.unreportedCount = unreportedCount;
        this.lastStage = lastStage;
        this.succeeded = succeeded;
        this.java = java;
        this.classes = classes == null ? Map.of() : Collections.unmodifiableMap(classes);
        this.jar = jar;
    }

    /** True if every stage asked for ran without an error (warnings allowed). */
    public boolean succeeded() {
        return succeeded;
    }

    /**
     * The last stage that ran; if the compilation failed, the one that reported the errors
     * (the check stage for name errors as for type errors: both are found in one run).
     */
    public Stage lastStage() {
        return lastStage;
    }

    /**
     * Every diagnostic passed to the listener, in the order reported: at most the first
     * {@value org.starl.lang.diag.Reporter#MAX_REPORTED}.
     */
    public List<Diagnostic> diagnostics() {
        return diagnostics;
    }

    /** The errors among {@link #diagnostics()}. */
    public List<Diagnostic> errors() {
        return diagnostics.stream().filter(Diagnostic::isError).toList();
    }

    /** How many errors the compiler found, including those past the first reported ones. */
    public int errorCount() {
        return errorCount;
    }

    /** How many diagnostics were found but not reported, past the first {@value org.starl.lang.diag.Reporter#MAX_REPORTED}. */
    public int unreportedCount() {
        return unreportedCount;
    }

    /** The generated Java, if the generate stage succeeded. */
    public Optional<GeneratedJava> java() {
        return Optional.ofNullable(java);
    }

    /** The class files by binary name, if javac ran. */
    public Map<String, byte[]> classes() {
        return classes;
    }

    /** The jar's bytes, if the jar stage ran. */
    public Optional<byte[]> jar() {
        return Optional.ofNullable(jar == null ? null : jar.clone());
    }

    /** Writes the jar to {@code path}. */
    public void writeJar(Path path) throws IOException {
        if (jar == null) {
            throw new IllegalStateException("no jar: the compilation stopped after the " + lastStage.label() + " stage");
        }
        Files.write(path, jar);
    }

    /** Writes the generated Java under {@code sourceRoot} (as {@code org/starl/apps/Formation.java}); returns its path. */
    public Path writeJava(Path sourceRoot) throws IOException {
        if (java == null) {
            throw new IllegalStateException("no Java: the compilation stopped after the " + lastStage.label() + " stage");
        }
        Path file = sourceRoot.resolve(java.relativePath());
        Files.createDirectories(file.getParent());
        Files.writeString(file, java.source());
        return file;
    }

    /**
     * Loads the compiled program class in a class loader of its own, whose parent (which must
     * see starl-runtime) is {@code parent}: how the simulator runs a program it just compiled.
     */
    public Class<? extends StarlProgram> loadProgram(ClassLoader parent) {
        if (classes.isEmpty() || java == null) {
            throw new IllegalStateException("no classes: the compilation stopped after the " + lastStage.label() + " stage");
        }
        try {
            return Class.forName(java.qualifiedName(), true, new MemoryClassLoader(classes, parent))
                    .asSubclass(StarlProgram.class);
        } catch (ClassNotFoundException e) {
            throw new IllegalStateException("the compiled classes do not hold " + java.qualifiedName(), e);
        }
    }

    /** A new instance of the compiled program for one robot. */
    public StarlProgram instantiate(AppContext ctx) {
        return instantiate(loadProgram(CompilationResult.class.getClassLoader()), ctx);
    }

    /** A new instance of a loaded program class for one robot. */
    public static StarlProgram instantiate(Class<? extends StarlProgram> type, AppContext ctx) {
        try {
            return type.getConstructor(AppContext.class).newInstance(ctx);
        } catch (InvocationTargetException e) {
            if (e.getCause() instanceof RuntimeException runtime) {
                throw runtime;
            }
            throw new IllegalStateException("the program's constructor failed", e.getCause());
        } catch (ReflectiveOperationException e) {
            throw new IllegalStateException(type.getName() + " is not a compiled StarL program", e);
        }
    }

    private static final class MemoryClassLoader extends ClassLoader {
        private final Map<String, byte[]> classes;

        MemoryClassLoader(Map<String, byte[]> classes, ClassLoader parent) {
            super(parent);
            this.classes = classes;
        }

        @Override
        protected Class<?> findClass(String name) throws ClassNotFoundException {
            byte[] bytes = classes.get(name);
            if (bytes == null) {
                throw new ClassNotFoundException(name);
            }
            return defineClass(name, bytes, 0, bytes.length);
        }

        @Override
        public InputStream getResourceAsStream(String name) {
            if (name.endsWith(".class")) {
                byte[] bytes = classes.get(name.substring(0, name.length() - 6).replace('/', '.'));
                if (bytes != null) {
                    return new ByteArrayInputStream(bytes);
                }
            }
            return super.getResourceAsStream(name);
        }

        @Override
        protected Enumeration<URL> findResources(String name) {
            return Collections.emptyEnumeration();
        }
    }
}
