package org.starl.lang.build;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.io.StringWriter;
import java.net.URI;
import java.nio.charset.StandardCharsets;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import javax.tools.DiagnosticCollector;
import javax.tools.FileObject;
import javax.tools.ForwardingJavaFileManager;
import javax.tools.JavaCompiler;
import javax.tools.JavaFileManager;
import javax.tools.JavaFileObject;
import javax.tools.SimpleJavaFileObject;
import javax.tools.StandardJavaFileManager;
import javax.tools.StandardLocation;
import javax.tools.ToolProvider;
import org.starl.lang.gen.GeneratedJava;
import org.starl.lang.gen.LineMap;
import org.starl.runtime.program.StarlProgram;

/**
 * The javac stage: compiles generated Java in memory with the JDK's own compiler, against
 * the class files of {@code starl-runtime} alone ({@link RuntimeClassPath}: found from where
 * {@link StarlProgram} was loaded, a jar, the shaded CLI jar, or a classes directory).
 */
public final class InMemoryJavac {
    private InMemoryJavac() {
    }

    /** Raised when javac rejects generated code: a bug of the compiler, never of the program. */
    public static final class JavacFailure extends RuntimeException {
        private static final long serialVersionUID = 1L;

        JavacFailure(String message) {
            super(message);
        }
    }

    /**
     * Starts javac on a small class of its own on a background thread, so that the JVM loads and
     * starts javac (its classes, the platform's symbols, the runtime's class files) while the
     * caller reads and checks a StarL program on its own thread: a compile from a fresh JVM is
     * mostly javac's start. Nothing of it is kept but what the JVM keeps anyway (loaded,
     * initialised, compiled classes); the compile proper is the same. Safe to call more than
     * once, and a failure of the warm-up is ignored (the compile proper reports its own).
     */
    public static void warmUpInBackground() {
        // Even finding javac loads classes: all of it happens on the warm-up's thread.
        Thread warmUp = new Thread(() -> {
            try {
                compile(new GeneratedJava(WARM_UP_PACKAGE, "WarmUp",
                        "package " + WARM_UP_PACKAGE + ";\n"
                                + "final class WarmUp { " + StarlProgram.class.getName() + " program;"
                                + " int twice(int x) { return 2 * x; } }\n", LineMap.of(new int[0])));
            } catch (RuntimeException ignored) {
                // No javac (a JRE), or anything else: the compile proper runs javac again and reports it.
            }
        }, "starl-javac-warm-up");
        warmUp.setDaemon(true);
        warmUp.start();
    }

    private static final String WARM_UP_PACKAGE = "org.starl.warmup";

    /**
     * Compiles {@code java} for Java 17.
     *
     * @return the class files by binary class name, in name order
     * @throws IllegalStateException if this JVM has no Java compiler (a JRE, not a JDK)
     * @throws JavacFailure          if javac reports an error
     */
    public static Map<String, byte[]> compile(GeneratedJava java) {
        JavaCompiler compiler = ToolProvider.getSystemJavaCompiler();
        if (compiler == null) {
            throw new IllegalStateException("this Java runtime has no Java compiler; run starl with a JDK 17 or newer");
        }
        DiagnosticCollector<JavaFileObject> diagnostics = new DiagnosticCollector<>();
        Map<String, byte[]> classes = new TreeMap<>();
        StandardJavaFileManager standard = compiler.getStandardFileManager(diagnostics, Locale.ROOT,
                StandardCharsets.UTF_8);
        RuntimeClassPath runtime = RuntimeClassPath.ofThisJvm();
        try (JavaFileManager files = new MemoryFileManager(standard, classes, runtime)) {
            List<String> options = new java.util.ArrayList<>(List.of("-proc:none", "-implicit:none", "-g"));
            if (runtime == null) {
                options.addAll(List.of("-classpath", System.getProperty("java.class.path", "")));
            } else {
                // The class path is the runtime's class files, served by the file manager; not the JVM's.
                standard.setLocation(StandardLocation.CLASS_PATH, List.of());
            }
            // On a JDK 17 its own platform classes are Java 17's: reading the release tables would only cost time.
            if (Runtime.version().feature() != 17) {
                options.addAll(List.of("--release", "17"));
            }
            StringWriter out = new StringWriter();
            boolean ok = compiler.getTask(out, files, diagnostics, options, null, List.of(new Source(java))).call();
            if (!ok) {
                StringBuilder report = new StringBuilder("javac rejected the generated class " + java.qualifiedName() + ":");
                diagnostics.getDiagnostics().forEach(d -> report.append("\n  line ").append(d.getLineNumber())
                        .append(": ").append(d.getMessage(Locale.ROOT)));
                throw new JavacFailure(report.toString());
            }
        } catch (IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
        return classes;
    }

    private static final class Source extends SimpleJavaFileObject {
        private final String text;

        Source(GeneratedJava java) {
            super(URI.create("string:///" + java.relativePath()), Kind.SOURCE);
            this.text = java.source();
        }

        @Override
        public CharSequence getCharContent(boolean ignoreEncodingErrors) {
            return text;
        }
    }

    private static final class MemoryFileManager extends ForwardingJavaFileManager<StandardJavaFileManager> {
        private final Map<String, byte[]> classes;
        /** The class path, or null for the standard file manager's. */
        private final RuntimeClassPath runtime;

        MemoryFileManager(StandardJavaFileManager standard, Map<String, byte[]> classes, RuntimeClassPath runtime) {
            super(standard);
            this.classes = classes;
            this.runtime = runtime;
        }

        @Override
        public boolean hasLocation(Location location) {
            return (runtime != null && location == StandardLocation.CLASS_PATH) || super.hasLocation(location);
        }

        @Override
        public Iterable<JavaFileObject> list(Location location, String packageName, Set<JavaFileObject.Kind> kinds,
                                             boolean recurse) throws IOException {
            if (runtime != null && location == StandardLocation.CLASS_PATH) {
                return kinds.contains(JavaFileObject.Kind.CLASS) ? runtime.list(packageName, recurse) : List.of();
            }
            return super.list(location, packageName, kinds, recurse);
        }

        @Override
        public String inferBinaryName(Location location, JavaFileObject file) {
            String name = RuntimeClassPath.binaryName(file);
            if (name == null) {
                name = JdkClassNames.binaryName(fileManager, location, file);
            }
            return name != null ? name : super.inferBinaryName(location, file);
        }

        @Override
        public boolean isSameFile(FileObject a, FileObject b) {
            if (a instanceof JavaFileObject first && RuntimeClassPath.binaryName(first) != null
                    || b instanceof JavaFileObject second && RuntimeClassPath.binaryName(second) != null) {
                return a.equals(b);
            }
            return super.isSameFile(a, b);
        }

        @Override
        public JavaFileObject getJavaFileForOutput(Location location, String className, JavaFileObject.Kind kind,
                                                   FileObject sibling) {
            return new SimpleJavaFileObject(URI.create("mem:///" + className.replace('.', '/') + kind.extension), kind) {
                @Override
                public OutputStream openOutputStream() {
                    return new ByteArrayOutputStream() {
                        @Override
                        public void close() {
                            classes.put(className, toByteArray());
                        }
                    };
                }
            };
        }
    }
}
