package org.starl.sim.view;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.awt.Color;
import java.awt.image.BufferedImage;
import java.io.File;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.TimeUnit;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.starl.sim.plot.RobotColours;

/**
 * The live view under Xvfb: a JVM of its own, on a display of its own, opens the viewer on a
 * Create and a quadrotor, runs, pauses, steps, switches a radio off and takes screenshots
 * ({@link ViewerProbe}); the screenshots must not be blank and must show each robot's colour.
 * Skipped, saying why, where Xvfb or the JDK's X11 library is missing.
 */
class ViewerTest {
    private static final Path APP = Path.of("..", "apps", "reach-avoid-tour", "tour.starl").toAbsolutePath().normalize();

    @TempDir
    Path dir;

    @Test
    @Timeout(value = 150, unit = TimeUnit.SECONDS)
    void theLiveViewShowsTheRobotsAndPausesAndSteps() throws Exception {
        Path xvfb = onPath("Xvfb");
        assumeTrue(xvfb != null, "Xvfb is not installed (apt-get install xvfb): the viewer test is skipped");
        Path xawt = Path.of(System.getProperty("java.home"), "lib", "libawt_xawt.so");
        assumeTrue(Files.exists(xawt), "this JDK has no X11 AWT (" + xawt + "): the viewer test is skipped");
        int display = freeDisplay();
        Process server = new ProcessBuilder(xvfb.toString(), ":" + display, "-screen", "0", "1400x900x24", "-nolisten",
                "tcp").redirectErrorStream(true).redirectOutput(dir.resolve("xvfb.log").toFile()).start();
        try {
            awaitSocket(display, server);
            Path scenario = dir.resolve("two-platforms.json");
            Files.writeString(scenario, """
                    {"name": "two-platforms", "app": "%s", "seed": 3, "until": 60,
                     "world": {"min": [0, 0, 0], "max": [5000, 3000, 3000],
                               "obstacles": [{"type": "box", "min": [2300, 0, 0], "max": [2700, 2000, 3000]}]},
                     "inputs": {"waypoints": [[1000, 1000, 1000], [4000, 1000, 1000], [4000, 2500, 1000]]},
                     "robots": [{"platform": "irobot-create", "start": [1000, 500, 0]},
                                {"platform": "ardrone2", "start": [600, 2000, 0]}]}
                    """.formatted(APP.toString().replace("\\", "\\\\")));
            ProcessBuilder probe = new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                    "-cp", System.getProperty("java.class.path"), "-Djava.awt.headless=false",
                    ViewerProbe.class.getName(), scenario.toString(), dir.toString());
            probe.environment().put("DISPLAY", ":" + display);
            probe.redirectErrorStream(true).redirectOutput(dir.resolve("probe.log").toFile());
            Process child = probe.start();
            boolean ended = child.waitFor(120, TimeUnit.SECONDS);
            if (!ended) {
                child.destroyForcibly();
            }
            String log = Files.readString(dir.resolve("probe.log"), StandardCharsets.UTF_8);
            assertThat(ended).as("the probe ended in time:\n" + log).isTrue();
            assertThat(child.exitValue()).as(log).isZero();
            assertThat(log).contains("paused at").contains("stepped to").contains("local ").contains("radio off").contains("replay at");
            for (String name : List.of("window.png", "world.png", "replay.png")) {
                BufferedImage image = ImageIO.read(dir.resolve(name).toFile());
                assertThat(image.getWidth()).as(name).isGreaterThan(600);
                assertThat(image.getHeight()).as(name).isGreaterThan(400);
                assertThat(distinctColours(image)).as(name + " is not blank").isGreaterThan(20);
                for (int id = 0; id < 2; id++) {
                    assertThat(count(image, RobotColours.of(id))).as(name + " shows robot " + id + "'s colour")
                            .isGreaterThan(30);
                }
            }
        } finally {
            server.destroy();
            if (!server.waitFor(5, TimeUnit.SECONDS)) {
                server.destroyForcibly();
            }
        }
    }

    private static Path onPath(String name) {
        for (String entry : System.getenv().getOrDefault("PATH", "").split(File.pathSeparator)) {
            Path candidate = Path.of(entry, name);
            if (Files.isExecutable(candidate)) {
                return candidate;
            }
        }
        return null;
    }

    private static int freeDisplay() {
        for (int n = 90; n < 400; n++) {
            if (!Files.exists(Path.of("/tmp/.X11-unix/X" + n)) && !Files.exists(Path.of("/tmp/.X" + n + "-lock"))) {
                return n;
            }
        }
        throw new IllegalStateException("no free X display between :90 and :399");
    }

    private static void awaitSocket(int display, Process server) {
        Path socket = Path.of("/tmp/.X11-unix/X" + display);
        await("Xvfb's socket").atMost(Duration.ofSeconds(10)).pollInterval(Duration.ofMillis(50)).until(() -> {
            assertThat(server.isAlive()).as("Xvfb :" + display + " started").isTrue();
            return Files.exists(socket);
        });
        assertThat(socket).as("Xvfb's socket").exists();
    }

    private static int distinctColours(BufferedImage image) {
        Set<Integer> colours = new HashSet<>();
        for (int y = 0; y < image.getHeight(); y += 2) {
            for (int x = 0; x < image.getWidth(); x += 2) {
                colours.add(image.getRGB(x, y) & 0xffffff);
            }
        }
        return colours.size();
    }

    private static int count(BufferedImage image, Color colour) {
        int n = 0;
        for (int y = 0; y < image.getHeight(); y++) {
            for (int x = 0; x < image.getWidth(); x++) {
                if ((image.getRGB(x, y) & 0xffffff) == (colour.getRGB() & 0xffffff)) {
                    n++;
                }
            }
        }
        return n;
    }
}
