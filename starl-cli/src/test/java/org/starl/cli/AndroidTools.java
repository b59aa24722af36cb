package org.starl.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.fail;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.File;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;

/**
 * The Android SDK's own tools from Debian's packages ({@code apksigner}, {@code aapt},
 * {@code zipalign}, {@code dexdump}), which check an APK independently of the code that made
 * it. Missing on a developer's machine, a test that needs one is skipped, saying which package
 * installs it; missing in CI (where {@code CI=true} and {@code .ci/run} installs them) it fails,
 * so that the check cannot pass by not running.
 */
final class AndroidTools {
    private AndroidTools() {
    }

    /** The tool's path; skips the test (fails it in CI) if it is not installed. */
    static Path require(String tool) {
        Path found = onPath(tool);
        if (found == null) {
            String message = tool + " is not installed (apt-get install " + tool + "): the APK check is skipped";
            if ("true".equals(System.getenv("CI"))) {
                fail(tool + " is not installed, and CI must run this check: .ci/run installs it (apt-get install "
                        + tool + ")");
            }
            assumeTrue(false, message);
        }
        return found;
    }

    /** Runs {@code command} and returns what it printed (standard output and error); it must exit 0. */
    static String run(String... command) throws IOException, InterruptedException {
        List<String> line = new ArrayList<>(List.of(command));
        line.set(0, require(command[0]).toString());
        Process process = new ProcessBuilder(line).redirectErrorStream(true).start();
        process.getOutputStream().close();
        String out;
        try {
            out = new String(process.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        } finally {
            if (!process.waitFor(60, TimeUnit.SECONDS)) {
                process.destroyForcibly();
            }
        }
        assertThat(process.exitValue()).as(String.join(" ", command) + " printed:\n" + out).isZero();
        return out;
    }

    private static Path onPath(String tool) {
        String path = System.getenv("PATH");
        if (path == null) {
            return null;
        }
        for (String dir : path.split(File.pathSeparator)) {
            Path candidate = Path.of(dir, tool);
            if (Files.isExecutable(candidate)) {
                return candidate;
            }
        }
        return null;
    }
}
