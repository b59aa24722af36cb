package org.starl.platforms.android;

import java.nio.file.Path;
import org.starl.json.FileLocation;

/**
 * A phone config that cannot be used, named as every JSON file of StarL names its errors:
 * {@code config:5:27: positions.port: expected an integer, found "nine"}.
 */
public final class PhoneConfigException extends Exception {
    private static final long serialVersionUID = 1L;

    /** The error at {@code line} and {@code column} (0 when unknown) of {@code file}, about the value at {@code keyPath}. */
    public PhoneConfigException(Path file, int line, int column, String keyPath, String message) {
        super(FileLocation.format(file, line, column, keyPath, message));
    }
}
