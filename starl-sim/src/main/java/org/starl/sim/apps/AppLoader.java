package org.starl.sim.apps;

import java.io.IOException;
import java.net.MalformedURLException;
import java.net.URL;
import java.net.URLClassLoader;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.jar.JarFile;
import java.util.jar.Manifest;
import org.starl.runtime.program.ProgramFactory;
import org.starl.runtime.program.StarlProgram;

/**
 * Loads the programs a scenario names: a {@code .jar} made by {@code starl compile} (its
 * manifest names the program class), or a {@code .starl} source compiled on the fly by the
 * {@link SourceCompiler} given. Each file is loaded once, however many robots run it.
 */
public final class AppLoader {
    /** Compiles a {@code .starl} file to a program, or explains why it cannot. */
    @FunctionalInterface
    public interface SourceCompiler {
        /** The program in {@code source}; diagnostics, if any, go in the exception's message. */
        ProgramFactory compile(Path source) throws AppException;
    }

    private final SourceCompiler sources;
    private final Map<Path, ProgramFactory> loaded = new LinkedHashMap<>();

    /** A loader that compiles {@code .starl} files with {@code sources}. */
    public AppLoader(SourceCompiler sources) {
        this.sources = sources;
    }

    /** The program in {@code app}. */
    public ProgramFactory load(Path app) throws AppException {
        Path key = app.toAbsolutePath().normalize();
        ProgramFactory factory = loaded.get(key);
        if (factory == null) {
            factory = key.toString().endsWith(".starl") ? sources.compile(key) : loadJar(key);
            loaded.put(key, factory);
        }
        return factory;
    }

    /** Every program loaded so far, by absolute path. */
    public Map<Path, ProgramFactory> loaded() {
        return loaded;
    }

    private static ProgramFactory loadJar(Path jar) throws AppException {
        if (!Files.isRegularFile(jar)) {
            throw new AppException(jar + ": no such file");
        }
        String programClass;
        try (JarFile file = new JarFile(jar.toFile())) {
            Manifest manifest = file.getManifest();
            programClass = manifest == null ? null : manifest.getMainAttributes().getValue(StarlProgram.MANIFEST_ATTRIBUTE);
        } catch (IOException e) {
            throw new AppException(jar + ": not a jar file (" + e.getMessage() + ")");
        }
        if (programClass == null) {
            throw new AppException(jar + ": the manifest names no program (attribute " + StarlProgram.MANIFEST_ATTRIBUTE
                    + "); make the jar with starl compile");
        }
        try {
            URLClassLoader loader = new URLClassLoader(new URL[] {jar.toUri().toURL()}, AppLoader.class.getClassLoader());
            return ProgramFactory.ofClass(Class.forName(programClass, true, loader));
        } catch (MalformedURLException | ClassNotFoundException | LinkageError e) {
            throw new AppException(jar + ": cannot load the program class " + programClass + " (" + e + ")");
        } catch (IllegalArgumentException e) {
            throw new AppException(jar + ": " + e.getMessage());
        }
    }
}
