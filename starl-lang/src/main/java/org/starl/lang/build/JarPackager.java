package org.starl.lang.build;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.util.Map;
import java.util.jar.Attributes;
import java.util.jar.JarEntry;
import java.util.jar.JarOutputStream;
import java.util.jar.Manifest;
import org.starl.runtime.program.StarlProgram;

/**
 * The jar stage: packages a program's classes with a manifest that names the program
 * class. The jar holds the program alone; it runs on {@code starl-runtime}. Entries carry a
 * fixed time, so the same program gives the same bytes.
 */
public final class JarPackager {
    /** The manifest attribute that names the .starl file the jar was compiled from. */
    public static final String SOURCE_ATTRIBUTE = "StarL-Source";
    private static final long FIXED_TIME_MS = 315_532_800_000L + 86_400_000L * 31; // 1980-02-01, the zip epoch's floor

    private JarPackager() {
    }

    /**
     * A jar of {@code classes} (binary name to bytes) whose manifest names {@code programClass}
     * in {@value StarlProgram#MANIFEST_ATTRIBUTE} and {@code sourceName} in {@value #SOURCE_ATTRIBUTE}.
     */
    public static byte[] pack(Map<String, byte[]> classes, String programClass, String sourceName) {
        Manifest manifest = new Manifest();
        Attributes main = manifest.getMainAttributes();
        main.put(Attributes.Name.MANIFEST_VERSION, "1.0");
        main.put(new Attributes.Name("Created-By"), "starl compile");
        main.put(new Attributes.Name(StarlProgram.MANIFEST_ATTRIBUTE), programClass);
        main.put(new Attributes.Name(SOURCE_ATTRIBUTE), sourceName);
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        try (JarOutputStream jar = new JarOutputStream(bytes)) {
            JarEntry manifestEntry = new JarEntry("META-INF/MANIFEST.MF");
            manifestEntry.setTime(FIXED_TIME_MS);
            jar.putNextEntry(manifestEntry);
            manifest.write(jar);
            jar.closeEntry();
            for (Map.Entry<String, byte[]> entry : classes.entrySet()) {
                JarEntry classEntry = new JarEntry(entry.getKey().replace('.', '/') + ".class");
                classEntry.setTime(FIXED_TIME_MS);
                jar.putNextEntry(classEntry);
                jar.write(entry.getValue());
                jar.closeEntry();
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return bytes.toByteArray();
    }
}
