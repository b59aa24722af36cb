package org.starl.sweep.falsify;

import java.nio.file.Path;
import org.starl.json.FileLocation;

/**
 * A search that cannot run: the message names the file and, where it can, the line, the column
 * and the key path, e.g. {@code tour.search.json:3:5: parameters.robots[0].start[0]: ...}.
 */
public final class SearchException extends Exception {
    private static final long serialVersionUID = 1L;

    /** An error at a known place in {@code file}; {@code line} 0 when unknown; {@code keyPath} may be empty. */
    public SearchException(Path file, int line, int column, String keyPath, String message) {
        super(FileLocation.format(file, line, column, keyPath, message));
    }

    /** An error another reader located already (the scenario loader's, the compiler's). */
    SearchException(String locatedMessage) {
        super(locatedMessage);
    }
}
