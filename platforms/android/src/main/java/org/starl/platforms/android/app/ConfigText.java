package org.starl.platforms.android.app;

import java.io.File;
import java.io.IOException;
import java.io.StringReader;
import java.util.Properties;
import org.starl.platforms.android.PhoneConfig;

/**
 * The robot config as the app gets it: the text of a properties file (docs/deployment.md),
 * loaded from a file or pasted. The app knows its program, so the config's {@code program} may
 * be left out; a config naming another program is refused. A relative
 * {@code groupKey.file} is relative to the app's files directory.
 */
public final class ConfigText {
    private ConfigText() {
    }

    /**
     * The config in {@code text} for the app that runs {@code program}.
     *
     * @param keyDirectory where a relative {@code groupKey.file} is looked for
     * @throws BadConfig naming the key that is wrong, or the key file that cannot be read
     */
    public static PhoneConfig parse(String text, String program, File keyDirectory) throws BadConfig {
        Properties properties = new Properties();
        try {
            properties.load(new StringReader(text));
        } catch (IOException | IllegalArgumentException e) {
            throw new BadConfig("config: not a properties file (" + e.getMessage() + ")");
        }
        String named = properties.getProperty("program");
        if (named == null || named.trim().isEmpty()) {
            properties.setProperty("program", program);
        } else if (!named.trim().equals(program)) {
            throw new BadConfig("config: program: this app runs " + program + ", the config names " + named.trim());
        }
        String keyFile = properties.getProperty("groupKey.file");
        if (keyFile != null && !new File(keyFile.trim()).isAbsolute()) {
            properties.setProperty("groupKey.file", new File(keyDirectory, keyFile.trim()).getPath());
        }
        try {
            return PhoneConfig.parse(properties);
        } catch (IllegalArgumentException e) {
            throw new BadConfig("config: " + e.getMessage());
        } catch (IOException e) {
            throw new BadConfig("config: groupKey.file: cannot read " + properties.getProperty("groupKey.file")
                    + " (" + e.getMessage() + ")");
        }
    }

    /** A config that cannot be used; the message names the key. */
    public static final class BadConfig extends Exception {
        private static final long serialVersionUID = 1L;

        public BadConfig(String message) {
            super(message);
        }
    }
}
