package org.starl.sim.scenario;

import java.nio.file.Path;
import org.starl.json.FileLocation;

/**
 * A scenario that cannot be run: the message names the file, and where it can, the line,
 * the column and the path of the key, e.g.
 * {@code wall.json:7:5: robots[1].platform: unknown platform 'irobot'; known platforms: ...}.
 */
public final class ScenarioException extends Exception {
    private static final long serialVersionUID = 1L;

    /** An error at a known place in {@code file}; {@code line} 0 when unknown; {@code keyPath} may be empty. */
    public ScenarioException(Path file, int line, int column, String keyPath, String message) {
        super(FileLocation.format(file, line, column, keyPath, message));
        this.keyPath = keyPath == null ? "" : keyPath;
        this.problem = message;
    }

    private final String keyPath;
    private final String problem;

    /** The path of the key the error is about ({@code robots[1].platform}), or empty. */
    public String keyPath() {
        return keyPath;
    }

    /** What is wrong, without the file, the place and the key path. */
    public String problem() {
        return problem;
    }
}
