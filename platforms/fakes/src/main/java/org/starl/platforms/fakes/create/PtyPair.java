package org.starl.platforms.fakes.create;

import java.io.BufferedReader;
import java.io.File;
import java.io.IOException;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * Two joined pseudo-terminals made by {@code socat -d -d pty,raw,echo=0 pty,raw,echo=0}: a
 * serial line for a driver on one end and a fake Create on the other. The robot's end may also
 * get a stable name, a symbolic link socat makes and removes when it ends. socat outlives the
 * driver closing and opening its end again, so one fake serves one {@code starl run} after
 * another.
 */
public final class PtyPair implements AutoCloseable {
    private static final Pattern PTY = Pattern.compile("PTY is (\\S+)");
    private static final long START_TIMEOUT_TENTHS = 100;

    /** The socat process. */
    public final Process socat;
    /** The device the robot's driver opens: the link, if one was asked for. */
    public final String robotEnd;
    /** The device the fake robot opens. */
    public final String fakeEnd;

    private PtyPair(Process socat, String robotEnd, String fakeEnd) {
        this.socat = socat;
        this.robotEnd = robotEnd;
        this.fakeEnd = fakeEnd;
    }

    /** True if socat is on the PATH. */
    public static boolean socatInstalled() {
        String path = System.getenv("PATH");
        if (path == null) {
            return false;
        }
        for (String dir : path.split(File.pathSeparator)) {
            if (new File(dir, "socat").canExecute()) {
                return true;
            }
        }
        return false;
    }

    /** Starts socat and waits (bounded) until it reports both ends. */
    public static PtyPair open() throws IOException, InterruptedException {
        return open(null);
    }

    /**
     * Starts socat, the robot's end also reached as {@code robotLink} (null for none), and waits
     * (bounded) until it reports both ends.
     *
     * @throws IOException if socat cannot start, fails (e.g. the link cannot be made) or does not report both ends
     */
    public static PtyPair open(String robotLink) throws IOException, InterruptedException {
        if (robotLink != null && (robotLink.contains(",") || robotLink.contains("!!") || robotLink.contains(":"))) {
            // socat would read these as its own separators.
            throw new IOException("the link " + robotLink + " cannot hold ',', ':' or '!!'");
        }
        String robotAddress = "pty,raw,echo=0" + (robotLink == null ? "" : ",link=" + robotLink);
        Process socat = new ProcessBuilder("socat", "-d", "-d", robotAddress, "pty,raw,echo=0").start();
        BlockingQueue<String> lines = new LinkedBlockingQueue<>();
        Thread reader = new Thread(() -> {
            try (BufferedReader err = new BufferedReader(
                    new InputStreamReader(socat.getErrorStream(), StandardCharsets.UTF_8))) {
                String line;
                while ((line = err.readLine()) != null) {
                    lines.add(line);
                }
            } catch (IOException e) {
                lines.add("stderr failed: " + e);
            }
        }, "socat-stderr");
        reader.setDaemon(true);
        reader.start();
        List<String> ptys = new ArrayList<>();
        List<String> seen = new ArrayList<>();
        boolean started = false;
        for (long tenth = 0; tenth < START_TIMEOUT_TENTHS && !started; tenth++) {
            String line = lines.poll(100, TimeUnit.MILLISECONDS);
            if (line == null) {
                if (!socat.isAlive()) {
                    throw new IOException("socat failed (exit code " + socat.exitValue() + "): " + errors(seen));
                }
                continue;
            }
            seen.add(line);
            Matcher m = PTY.matcher(line);
            if (m.find()) {
                ptys.add(m.group(1));
            }
            started = line.contains("starting data transfer loop");
        }
        if (ptys.size() != 2) {
            socat.destroyForcibly();
            throw new IOException("socat did not report two pseudo-terminals: " + seen);
        }
        return new PtyPair(socat, robotLink == null ? ptys.get(0) : robotLink, ptys.get(1));
    }

    /** socat's error lines without their time stamps ({@code ... socat[42] E symlink(...): File exists}), or all it said. */
    private static String errors(List<String> lines) {
        List<String> errors = new ArrayList<>();
        for (String line : lines) {
            int at = line.indexOf("] E ");
            if (at >= 0) {
                errors.add(line.substring(at + 4));
            }
        }
        return String.join("; ", errors.isEmpty() ? lines : errors);
    }

    @Override
    public void close() throws InterruptedException {
        socat.destroy();
        if (!socat.waitFor(5, TimeUnit.SECONDS)) {
            socat.destroyForcibly();
        }
    }
}
