package org.starl.json;

import java.nio.file.Path;

/**
 * How every error in a JSON file of StarL's names its place: {@code file:line:column: keyPath: message},
 * the line and column left out when unknown (0), the key path when empty.
 */
public final class FileLocation {
    private FileLocation() {
    }

    /** {@code wall.json:7:5: robots[1].platform: unknown platform 'irobot'}. */
    public static String format(Path file, int line, int column, String keyPath, String message) {
        StringBuilder text = new StringBuilder(String.valueOf(file));
        if (line > 0) {
            text.append(':').append(line);
            if (column > 0) {
                text.append(':').append(column);
            }
        }
        text.append(": ");
        if (keyPath != null && !keyPath.isEmpty()) {
            text.append(keyPath).append(": ");
        }
        return text.append(message).toString();
    }
}
