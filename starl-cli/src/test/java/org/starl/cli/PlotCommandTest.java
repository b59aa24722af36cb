package org.starl.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code starl plot}, {@code starl sim --plot} and {@code starl replay --screenshot} on the wall tour. */
class PlotCommandTest {
    private static final Path EXAMPLES = Path.of("..", "examples").toAbsolutePath().normalize();

    @TempDir
    Path dir;



    @Test
    void simPlotsAtTheEndAndPlotAndReplayDrawTheTrace() throws Exception {
        Path trace = dir.resolve("tour.jsonl");
        CliRun sim = CliRun.of("sim", EXAMPLES.resolve("wall-tour.json").toString(), "--until", "20", "--trace", trace.toString(),
                "--plot", dir.resolve("sim-plots").toString());
        assertThat(sim.exitCode()).as(sim.err()).isZero();
        assertThat(sim.out()).contains("plot: ").contains("trajectories.png");
        assertPngs(dir.resolve("sim-plots"));

        CliRun plot = CliRun.of("plot", trace.toString(), "-o", dir.resolve("plots").toString());
        assertThat(plot.exitCode()).as(plot.err()).isZero();
        assertPngs(dir.resolve("plots"));

        Path shot = dir.resolve("shot.png");
        CliRun replay = CliRun.of("replay", trace.toString(), "--screenshot", shot.toString(), "--at", "10", "--size", "640x480");
        assertThat(replay.exitCode()).as(replay.err()).isZero();
        BufferedImage image = ImageIO.read(shot.toFile());
        assertThat(image.getWidth()).isEqualTo(640);
        assertThat(image.getHeight()).isEqualTo(480);
    }

    @Test
    void simPlotsWithoutATraceOptionAndLeavesNoTraceBehind() throws Exception {
        CliRun sim = CliRun.of("sim", EXAMPLES.resolve("wall-tour.json").toString(), "--until", "5", "--plot",
                dir.resolve("p").toString());
        assertThat(sim.exitCode()).as(sim.err()).isZero();
        assertThat(sim.out()).doesNotContain("trace: ");
        assertPngs(dir.resolve("p"));
    }

    @Test
    void badInputAndBadOptions() throws Exception {
        Path bad = dir.resolve("bad.jsonl");
        Files.writeString(bad, "{\"ev\":\"pos\"}\n");
        CliRun plot = CliRun.of("plot", bad.toString(), "-o", dir.resolve("x").toString());
        assertThat(plot.exitCode()).isEqualTo(65);
        assertThat(plot.err()).contains("bad.jsonl:1: the first line must be the header");
        assertThat(CliRun.of("plot", bad.toString()).exitCode()).as("-o is required").isEqualTo(64);
        assertThat(CliRun.of("replay", bad.toString(), "--at", "3").exitCode()).isEqualTo(64);
        assertThat(CliRun.of("replay", bad.toString(), "--screenshot", "x.png", "--size", "big").exitCode()).isEqualTo(64);
        CliRun both = CliRun.of("sim", EXAMPLES.resolve("wall-tour.json").toString(), "--gui", "--headless");
        assertThat(both.exitCode()).isEqualTo(64);
        assertThat(both.err()).contains("--gui and --headless");
    }

    @Test
    void anEmptyOrNonUtf8TraceIsExit65ForPlotAndReplayWithItsLocation() throws Exception {
        Path empty = dir.resolve("empty.jsonl");
        Files.writeString(empty, "");
        CliRun plot = CliRun.of("plot", empty.toString(), "-o", dir.resolve("x").toString());
        assertThat(plot.exitCode()).isEqualTo(65);
        assertThat(plot.err()).isEqualTo(empty + ": the trace is empty (expected a header line {\"ev\": \"meta\", ...})\n");
        Path latin1 = dir.resolve("latin1.jsonl");
        Files.write(latin1, new byte[] {'{', '"', 'e', 'v', '"', ':', '"', (byte) 0xe9, '"', '}', '\n'});
        CliRun replay = CliRun.of("replay", latin1.toString(), "--screenshot", dir.resolve("s.png").toString());
        assertThat(replay.exitCode()).isEqualTo(65);
        assertThat(replay.err()).isEqualTo(latin1 + ":1:8: not UTF-8 text: byte 0xe9 cannot start or continue a "
                + "character here\n");
    }

    @Test
    void aTraceWithoutItsEndLineIsPlottedAsFarAsItGoesWithAWarning() throws Exception {
        Path cut = dir.resolve("cut.jsonl");
        Files.writeString(cut, ReplayCommandTest.TRACE.substring(0, ReplayCommandTest.TRACE.indexOf("{\"ev\":\"end\"")));
        CliRun plot = CliRun.of("plot", cut.toString(), "-o", dir.resolve("cut-plots").toString());
        assertThat(plot.exitCode()).as(plot.err()).isZero();
        assertThat(plot.err()).isEqualTo("starl plot: warning: " + cut + ":7: the trace stops here without its end "
                + "line: the run did not finish writing it (it was killed, or the disk filled), so what follows this "
                + "line is missing\n");
        assertPngs(dir.resolve("cut-plots"));
    }

    @Test
    void aHeadlessRunLoadsNeitherTheViewerNorSwing() throws Exception {
        Path java = Path.of(System.getProperty("java.home"), "bin", "java");
        Process child = new ProcessBuilder(java.toString(), "-verbose:class", "-cp", System.getProperty("java.class.path"),
                StarlCommand.class.getName(), "sim", EXAMPLES.resolve("wall-tour.json").toString(), "--until", "1")
                .redirectErrorStream(true).redirectOutput(dir.resolve("classes.log").toFile()).start();
        assertThat(child.waitFor(60, TimeUnit.SECONDS)).isTrue();
        String log = Files.readString(dir.resolve("classes.log"));
        assertThat(child.exitValue()).as(log).isZero();
        assertThat(log).contains("org.starl.sim.engine.Simulation").doesNotContain("javax.swing.")
                .doesNotContain("org.starl.sim.view.");
    }

    private static void assertPngs(Path plots) throws Exception {
        for (String name : new String[] {"trajectories.png", "positions.png", "flags.png"}) {
            BufferedImage image = ImageIO.read(plots.resolve(name).toFile());
            assertThat(image.getWidth()).as(name).isEqualTo(1000);
            assertThat(image.getHeight()).as(name).isEqualTo(700);
        }
    }
}
