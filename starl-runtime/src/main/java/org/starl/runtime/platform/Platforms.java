package org.starl.runtime.platform;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.ServiceLoader;

/** The platforms on the class path, found with {@link ServiceLoader}; none is named here. */
public final class Platforms {
    private Platforms() {
    }

    /** Every platform found, sorted by name. */
    public static List<Platform> all() {
        return all(Platforms.class.getClassLoader());
    }

    /** Every platform that {@code loader} finds, sorted by name. */
    public static List<Platform> all(ClassLoader loader) {
        List<Platform> found = new ArrayList<>();
        for (Platform platform : ServiceLoader.load(Platform.class, loader)) {
            found.add(platform);
        }
        found.sort(Comparator.comparing(Platform::name));
        return found;
    }

    /**
     * The platform called {@code name}.
     *
     * @throws IllegalArgumentException naming the platforms there are, if none is called so
     */
    public static Platform named(String name) {
        List<Platform> platforms = all();
        for (Platform platform : platforms) {
            if (platform.name().equals(name)) {
                return platform;
            }
        }
        List<String> names = new ArrayList<>();
        for (Platform platform : platforms) {
            names.add(platform.name());
        }
        throw new IllegalArgumentException("unknown platform '" + name + "'; "
                + (names.isEmpty() ? "no platform is installed" : "known platforms: " + String.join(", ", names)));
    }
}
