package org.starl.cli;

import java.nio.file.Path;

/** A robot config that cannot be used: {@code FILE: FIELD: what is wrong}. */
final class RobotConfigException extends Exception {
    private static final long serialVersionUID = 1L;

    RobotConfigException(Path file, String field, String message) {
        super(file + ": " + (field == null || field.isEmpty() ? "" : field + ": ") + message);
    }
}
