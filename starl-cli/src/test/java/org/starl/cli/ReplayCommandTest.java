package org.starl.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.stream.ImageInputStream;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code starl replay} without a window: the moment of --screenshot, the animation of --gif, an incomplete trace. */
class ReplayCommandTest {
    /** A Create that drives 1.2 m along x in 6 s. */
    static final String TRACE = """
            {"ev":"meta","format":"starl-trace/1","scenario":"drive","seed":1,"robots":[{"id":0,"platform":"irobot-create","qdMm":50,"dtS":1,"radiusMm":165,"dims":2}]}
            {"ev":"world","t":0,"min":[0,0,0],"max":[3000,2000,3000],"obstacles":[],"waypoints":[[1700,1000,0]]}
            {"ev":"pos","t":0,"robot":0,"x":500,"y":1000,"z":0,"yaw":0}
            {"ev":"reachavoid","t":0,"robot":0,"target":{"x":1700,"y":1000,"z":0},"unsafe":[]}
            {"ev":"pos","t":2,"robot":0,"x":900,"y":1000,"z":0,"yaw":0}
            {"ev":"pos","t":4,"robot":0,"x":1300,"y":1000,"z":0,"yaw":0}
            {"ev":"pos","t":6,"robot":0,"x":1700,"y":1000,"z":0,"yaw":0}
            {"ev":"end","t":6.25,"reason":"until"}
            """;

    @TempDir
    static Path dir;
    static Path trace;

    @BeforeAll
    static void write() throws Exception {
        trace = Files.writeString(dir.resolve("drive.jsonl"), TRACE);
    }

    @Test
    void aMomentAfterTheEndIsAUsageErrorNamingTheTracesEnd() {
        CliRun replay = CliRun.of("replay", trace.toString(), "--screenshot", dir.resolve("late.png").toString(),
                "--at", "999");
        assertThat(replay.exitCode()).isEqualTo(64);
        assertThat(replay.err()).isEqualTo("starl replay: --at 999: after the end of " + trace
                + ", which ends at 6.250 s\n");
        assertThat(dir.resolve("late.png")).doesNotExist();
        CliRun atTheEnd = CliRun.of("replay", trace.toString(), "--screenshot", dir.resolve("end.png").toString(),
                "--at", "6.25");
        assertThat(atTheEnd.exitCode()).as(atTheEnd.err()).isZero();
    }

    @Test
    void theGifHasAFrameForEachFrameTimeOfItsPlayAndReadsBack() throws Exception {
        Path gif = dir.resolve("out/drive.gif");
        CliRun replay = CliRun.of("replay", trace.toString(), "--gif", gif.toString(), "--fps", "4", "--speed", "2",
                "--size", "320x200");
        assertThat(replay.exitCode()).as(replay.err()).isZero();
        // At twice real time, 4 frames a second show the run every 0.5 s: 0 to 6 s, and a last frame at its end, 6.25 s.
        assertThat(replay.out()).isEqualTo("replay: " + gif + " (14 frames, 2 times real time, 3.5 s)\n");
        try (ImageInputStream in = ImageIO.createImageInputStream(gif.toFile())) {
            ImageReader reader = ImageIO.getImageReadersByFormatName("gif").next();
            reader.setInput(in);
            assertThat(reader.getNumImages(true)).isEqualTo(14);
            BufferedImage first = reader.read(0);
            BufferedImage last = reader.read(13);
            assertThat(first.getWidth()).isEqualTo(320);
            assertThat(first.getHeight()).isEqualTo(200);
            assertThat(differingPixels(first, last)).as("the robot moved between the first frame and the last")
                    .isGreaterThan(100);
            String delay = ((javax.imageio.metadata.IIOMetadataNode) reader.getImageMetadata(1)
                    .getAsTree("javax_imageio_gif_image_1.0")).getElementsByTagName("GraphicControlExtension").item(0)
                    .getAttributes().getNamedItem("delayTime").getNodeValue();
            assertThat(delay).as("a quarter of a second, in hundredths").isEqualTo("25");
        }
    }

    @Test
    void gifOptionsWithoutAGifAndAGifTooLongAreUsageErrors() {
        CliRun fps = CliRun.of("replay", trace.toString(), "--fps", "5");
        assertThat(fps.exitCode()).isEqualTo(64);
        assertThat(fps.err()).isEqualTo("starl replay: --fps and --speed go with --gif\n");
        CliRun tooMany = CliRun.of("replay", trace.toString(), "--gif", dir.resolve("long.gif").toString(), "--fps", "50",
                "--speed", "0.01");
        assertThat(tooMany.exitCode()).isEqualTo(64);
        assertThat(tooMany.err()).startsWith("starl replay: --gif: 31,251 frames").endsWith("raise --speed or lower --fps\n");
    }

    @Test
    void aTraceWithoutItsEndLineIsReplayedWithAWarningNamingItsLastLine() throws Exception {
        Path cut = Files.writeString(dir.resolve("cut.jsonl"), TRACE.substring(0, TRACE.indexOf("{\"ev\":\"end\"")));
        CliRun replay = CliRun.of("replay", cut.toString(), "--screenshot", dir.resolve("cut.png").toString());
        assertThat(replay.exitCode()).as(replay.err()).isZero();
        assertThat(replay.err()).startsWith("starl replay: warning: " + cut + ":7: the trace stops here without its "
                + "end line");
        assertThat(dir.resolve("cut.png")).isRegularFile();
    }

    private static int differingPixels(BufferedImage a, BufferedImage b) {
        int differing = 0;
        for (int y = 0; y < a.getHeight(); y++) {
            for (int x = 0; x < a.getWidth(); x++) {
                if (a.getRGB(x, y) != b.getRGB(x, y)) {
                    differing++;
                }
            }
        }
        return differing;
    }
}
