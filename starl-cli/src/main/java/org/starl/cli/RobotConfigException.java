package org.starl.cli;

import java.nio.file.Path;
import org.starl.json.FileLocation;

/**
 * A robot config that cannot be used, named as every JSON file of StarL names its errors:
 * {@code robot0.json:4:15: platform.device: no such device /dev/ttyUSB0} (the line and column
 * left out where the file could not be read).
 */
final class RobotConfigException extends Exception {
    private static final long serialVersionUID = 1L;

    RobotConfigException(Path file, int line, int column, String keyPath, String message) {
        super(FileLocation.format(file, line, column, keyPath, message));
    }
}
