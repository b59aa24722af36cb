package org.starl.platforms.irobotcreate.driver;

import java.io.IOException;
import java.io.OutputStream;
import java.io.UncheckedIOException;

/**
 * The wire towards a Create: writes whole Open Interface commands to an {@link OutputStream},
 * one at a time, so that commands from different threads (the motion driver's and the sensor
 * reader's) never interleave.
 */
public final class OiCommandPort implements AutoCloseable {
    private final OutputStream out;
    private final Object writeLock = new Object();

    /** A port writing to {@code out}. */
    public OiCommandPort(OutputStream out) {
        this.out = out;
    }

    /**
     * Writes {@code bytes} and flushes them.
     *
     * @throws UncheckedIOException if the stream fails
     */
    public void write(byte[] bytes) {
        synchronized (writeLock) {
            try {
                out.write(bytes);
                out.flush();
            } catch (IOException e) {
                throw new UncheckedIOException("writing to the Create failed", e);
            }
        }
    }

    /** Closes the stream; a failure to close is ignored (the link is going anyway). */
    @Override
    public void close() {
        try {
            out.close();
        } catch (IOException e) {
            // Closing anyway.
        }
    }
}
