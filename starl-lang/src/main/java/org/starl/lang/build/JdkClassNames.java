package org.starl.lang.build;

import java.io.IOException;
import javax.tools.JavaFileManager;
import javax.tools.JavaFileManager.Location;
import javax.tools.JavaFileObject;
import javax.tools.StandardLocation;

/**
 * The binary names of the JDK's own class files, as javac infers them, without what that costs
 * it. To know what a package of the JDK holds, javac lists it in the module image and infers the
 * name of every file listed, well over a thousand files in a compilation; and each inference
 * first asks the module's location whether it is module-oriented, which a location of the image
 * answers by compiling a regular expression ({@link Location#isModuleOrientedLocation()}'s
 * default). That took some 15-18 ms per 884 files in a cold JVM, twice a compile (the warm-up and
 * the compile proper), against 3 ms here.
 *
 * <p>A file of the image is named {@code /modules/MODULE/PACKAGE-PATH/CLASS.class}, the layout of
 * the {@code jrt:} file system; its binary name is the path after the module's directory.
 */
final class JdkClassNames {
    private static final String IMAGE_ROOT = "/modules/";
    private static final String CLASS_SUFFIX = ".class";

    private JdkClassNames() {
    }

    /**
     * The binary name of {@code file}, listed by {@code javac} for {@code location}; null if it is
     * not a class file of one of the running JDK's modules (javac is then to infer it).
     */
    static String binaryName(JavaFileManager javac, Location location, JavaFileObject file) {
        if (file.getKind() != JavaFileObject.Kind.CLASS) {
            return null;
        }
        String name = file.getName();
        int moduleEnd = name.indexOf('/', IMAGE_ROOT.length());
        if (!name.startsWith(IMAGE_ROOT) || !name.endsWith(CLASS_SUFFIX) || moduleEnd < 0) {
            return null;
        }
        String module = name.substring(IMAGE_ROOT.length(), moduleEnd);
        try {
            // Only the location of that module of the JDK: a directory named /modules elsewhere is not the image.
            if (javac.getLocationForModule(StandardLocation.SYSTEM_MODULES, module) != location) {
                return null;
            }
        } catch (IOException | IllegalArgumentException | UnsupportedOperationException unknown) {
            return null;
        }
        return name.substring(moduleEnd + 1, name.length() - CLASS_SUFFIX.length()).replace('/', '.');
    }
}
