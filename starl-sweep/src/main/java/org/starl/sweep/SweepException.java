package org.starl.sweep;

import java.nio.file.Path;
import org.starl.json.FileLocation;

/**
 * A sweep that cannot run: the message names the file and, where it can, the line, the column
 * and the key path, e.g. {@code tour.sweep.json:9:7: axes[0].network.loss: ...}.
 */
public final class SweepException extends Exception {
    private static final long serialVersionUID = 1L;

    /** An error at a known place in {@code file}; {@code line} 0 when unknown; {@code keyPath} may be empty. */
    public SweepException(Path file, int line, int column, String keyPath, String message) {
        super(FileLocation.format(file, line, column, keyPath, message));
    }
}
