package org.starl.platforms.android.app;

import java.io.File;
import java.nio.file.Paths;
import org.starl.platforms.android.PhoneConfig;
import org.starl.platforms.android.PhoneConfigException;

/**
 * The robot config as the app gets it: the text of a JSON file (docs/deployment.md), loaded from a
 * file or pasted, named {@code config} in its errors ({@code config:5:27: positions.port: ...}).
 * The app knows its program, so the config's {@code program} may be left out; a config naming
 * another program is refused. A relative {@code groupKey.file} is relative to the app's files directory.
 */
public final class ConfigText {
    /** How errors name the text: it has no file name of its own once pasted. */
    public static final String NAME = "config";

    private ConfigText() {
    }

    /**
     * The config in {@code text} for the app that runs {@code program}.
     *
     * @param keyDirectory where a relative {@code groupKey.file} is looked for
     * @throws BadConfig at the line and column of the value that is wrong, naming its key, or the key file that cannot be read
     */
    public static PhoneConfig parse(String text, String program, File keyDirectory) throws BadConfig {
        try {
            return PhoneConfig.parse(Paths.get(NAME), text, keyDirectory.toPath(), program);
        } catch (PhoneConfigException e) {
            throw new BadConfig(e.getMessage());
        }
    }

    /** A config that cannot be used; the message names the line, the column and the key. */
    public static final class BadConfig extends Exception {
        private static final long serialVersionUID = 1L;

        public BadConfig(String message) {
            super(message);
        }
    }
}
