package org.starl.bench;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;

/** The StarL apps the benchmark jar carries (bench/pom.xml copies them in under {@code apps/}). */
final class BundledApps {
    private BundledApps() {
    }

    /** Writes the bundled app {@code name} (e.g. {@code patrol.starl}) into {@code dir} and returns its path. */
    static Path copy(String name, Path dir) {
        try (InputStream app = BundledApps.class.getResourceAsStream("/apps/" + name)) {
            if (app == null) {
                throw new IllegalStateException("the app " + name + " is missing from the benchmark jar");
            }
            Path file = dir.resolve(name);
            Files.copy(app, file);
            return file;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
