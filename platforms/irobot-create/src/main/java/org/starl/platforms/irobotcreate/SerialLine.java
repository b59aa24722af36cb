package org.starl.platforms.irobotcreate;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;

/**
 * Sets a serial device's speed and raw mode with {@code stty} before it is opened as a file:
 * the Create's Open Interface wants 8 data bits, no parity, one stop bit, no flow control and
 * no byte translation (docs/deployment.md).
 */
final class SerialLine {
    private static final long STTY_TIMEOUT_S = 10;

    private SerialLine() {
    }

    /** Configures {@code device} at {@code baud}. */
    static void configure(Path device, int baud) throws IOException {
        Process stty = new ProcessBuilder("stty", "-F", device.toString(), Integer.toString(baud), "raw", "-echo",
                "cs8", "-parenb", "-cstopb", "-crtscts", "-ixon", "-ixoff", "clocal")
                .redirectErrorStream(true).start();
        String output;
        try (InputStream in = stty.getInputStream()) {
            ByteArrayOutputStream bytes = new ByteArrayOutputStream();
            byte[] buffer = new byte[256];
            for (int n = in.read(buffer); n >= 0; n = in.read(buffer)) {
                bytes.write(buffer, 0, n);
            }
            output = new String(bytes.toByteArray(), StandardCharsets.UTF_8).trim();
        }
        try {
            if (!stty.waitFor(STTY_TIMEOUT_S, TimeUnit.SECONDS)) {
                stty.destroyForcibly();
                throw new IOException("stty did not finish on " + device);
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IOException("interrupted while configuring " + device, e);
        }
        if (stty.exitValue() != 0) {
            throw new IOException("stty could not set " + device + " to " + baud + " baud: " + output);
        }
    }
}
