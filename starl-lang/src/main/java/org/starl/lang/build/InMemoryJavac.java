package org.starl.lang.build;

import java.io.ByteArrayOutputStream;
import java.io.OutputStream;
import java.io.StringWriter;
import java.net.URI;
import java.net.URISyntaxException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import javax.tools.DiagnosticCollector;
import javax.tools.FileObject;
import javax.tools.ForwardingJavaFileManager;
import javax.tools.JavaCompiler;
import javax.tools.JavaFileManager;
import javax.tools.JavaFileObject;
import javax.tools.SimpleJavaFileObject;
import javax.tools.StandardJavaFileManager;
import javax.tools.ToolProvider;
import org.starl.lang.gen.GeneratedJava;
import org.starl.runtime.program.StarlProgram;

/**
 * The javac stage: compiles generated Java in memory with the JDK's own compiler, against
 * the class path that holds {@code starl-runtime} (found from where {@link StarlProgram}
 * was loaded: a jar, the shaded CLI jar, or a classes directory).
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
        try (JavaFileManager files = new MemoryFileManager(standard, classes)) {
            List<String> options = new java.util.ArrayList<>(List.of("-proc:none", "-implicit:none", "-g",
                    "-classpath", runtimeClassPath()));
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
        } catch (java.io.IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
        return classes;
    }

    /** Where starl-runtime's classes are, as a class path. */
    static String runtimeClassPath() {
        try {
            URI location = StarlProgram.class.getProtectionDomain().getCodeSource().getLocation().toURI();
            return Path.of(location).toString();
        } catch (URISyntaxException | NullPointerException e) {
            return System.getProperty("java.class.path", "");
        }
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

        MemoryFileManager(StandardJavaFileManager standard, Map<String, byte[]> classes) {
            super(standard);
            this.classes = classes;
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
