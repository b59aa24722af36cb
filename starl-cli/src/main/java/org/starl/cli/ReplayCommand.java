package org.starl.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.Callable;
import javax.imageio.ImageIO;
import org.starl.sim.trace.RecordedRun;
import org.starl.sim.trace.TraceFormatException;
import org.starl.sim.view.Replays;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine;

/**
 * {@code starl replay TRACE.jsonl}: a recorded run in the live view, with a time slider; or one
 * picture of it ({@code --screenshot}), or an animation ({@code --gif}), drawn off-screen.
 */
@Command(name = "replay", mixinStandardHelpOptions = true,
        description = {"Show a recorded run in the live view, with a time slider; or write it as a PNG or a GIF.",
            "A click on a robot shows its variables at the replay's time, the recorded ones among them. Without "
                + "opening a window, --screenshot writes the view at one moment as a PNG and --gif the whole run as "
                + "an animated GIF."},
        footerHeading = "%nExamples:%n",
        footer = {"  starl replay out/tour.jsonl",
            "  starl replay out/tour.jsonl --screenshot out/tour-30s.png --at 30",
            "  starl replay out/tour.jsonl --gif out/tour.gif --fps 10 --speed 4"},
        exitCodeListHeading = "%nExit codes:%n",
        exitCodeList = {"0:shown, or written (a trace without its end line is replayed as far as it goes, with a warning)",
            "64:a bad option: --at after the end of the trace, --size not WxH, no display for the window",
            "65:the trace cannot be read",
            "66:the trace does not exist or cannot be read",
            "73:the picture or the animation cannot be written"})
final class ReplayCommand implements Callable<Integer> {
    /** The most frames of a GIF: more would take long to write and make a huge file. */
    static final int MAX_GIF_FRAMES = 3_000;
    /** How long the GIF of a long run plays by default, seconds: it is sped up to fit. */
    static final double DEFAULT_GIF_S = 20;

    @Parameters(paramLabel = "TRACE.jsonl", description = "a trace written by starl sim or starl run")
    private Path traceFile;

    @Option(names = "--screenshot", paramLabel = "FILE.png", description = "write the view at --at to FILE.png")
    private Path screenshot;

    @Option(names = "--at", paramLabel = "S",
            description = "the moment of --screenshot, seconds from 0 to the trace's end (default: the end)")
    private Double atS;

    @Option(names = "--gif", paramLabel = "FILE.gif",
            description = "write the whole run as an animated GIF (the pictures of --screenshot, one per frame)")
    private Path gif;

    @Option(names = "--fps", paramLabel = "N", defaultValue = "10",
            description = "frames per second of --gif, 1 to 50 (default: ${DEFAULT-VALUE})")
    private int framesPerS;

    @Option(names = "--speed", paramLabel = "X",
            description = "play --gif at X times real time (default: real time, or faster so that the GIF lasts "
                    + "at most 20 s)")
    private Double speed;

    @Option(names = "--size", paramLabel = "WxH", defaultValue = "900x600",
            description = "the size of --screenshot and --gif, pixels (default: ${DEFAULT-VALUE})")
    private String size;

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws IOException, InterruptedException {
        PrintWriter err = spec.commandLine().getErr();
        PrintWriter out = spec.commandLine().getOut();
        String name = spec.qualifiedName();
        int[] wh = parseSize(size);
        if (wh == null) {
            err.println(name + ": --size " + size + ": expected WIDTHxHEIGHT in pixels, each 1 to 10000, e.g. 900x600");
            return StarlCommand.EXIT_USAGE;
        }
        if (atS != null && !(atS >= 0)) {
            err.println(name + ": --at " + atS + ": expected a time in seconds >= 0");
            return StarlCommand.EXIT_USAGE;
        }
        if (atS != null && screenshot == null) {
            err.println(name + ": --at goes with --screenshot");
            return StarlCommand.EXIT_USAGE;
        }
        if (gif == null && (speed != null || spec.commandLine().getParseResult().hasMatchedOption("--fps"))) {
            err.println(name + ": --fps and --speed go with --gif");
            return StarlCommand.EXIT_USAGE;
        }
        if (framesPerS < 1 || framesPerS > 50) {
            err.println(name + ": --fps " + framesPerS + ": expected 1 to 50 frames per second");
            return StarlCommand.EXIT_USAGE;
        }
        if (speed != null && !(speed > 0 && speed <= 1e6)) {
            err.println(name + ": --speed " + speed + ": expected a factor above 0, at most 1,000,000");
            return StarlCommand.EXIT_USAGE;
        }
        RecordedRun run;
        try {
            run = RecordedRuns.read(traceFile, err, name);
        } catch (TraceFormatException e) {
            err.println(e.getMessage());
            return StarlCommand.EXIT_BAD_INPUT;
        }
        if (atS != null && atS > run.endS()) {
            err.println(String.format(Locale.ROOT, "%s: --at %s: after the end of %s, which ends at %.3f s", name,
                    number(atS), traceFile, run.endS()));
            return StarlCommand.EXIT_USAGE;
        }
        if (screenshot == null && gif == null) {
            if (java.awt.GraphicsEnvironment.isHeadless()) {
                err.println(name + ": no display to open a window on (is DISPLAY set?); --screenshot and --gif need none");
                return StarlCommand.EXIT_USAGE;
            }
            Replays.show(run);
            return 0;
        }
        Headless.ensure();
        if (screenshot != null) {
            try {
                ImageIO.write(Replays.render(run, atS != null ? atS : run.endS(), wh[0], wh[1]), "png",
                        CannotCreateOutput.parentsOf(screenshot).toFile());
            } catch (IOException e) {
                throw CannotCreateOutput.writing(screenshot, e);
            }
            out.println("replay: " + screenshot);
        }
        if (gif != null) {
            double playSpeed = speed != null ? speed : Math.max(1, run.endS() / DEFAULT_GIF_S);
            int frames = Replays.gifFrames(run.endS(), framesPerS, playSpeed);
            if (frames > MAX_GIF_FRAMES) {
                err.println(String.format(Locale.ROOT, "%s: --gif: %,d frames (%.1f s of run at %s times real time, %d "
                        + "a second) are more than %,d; raise --speed or lower --fps", name, frames, run.endS(),
                        number(playSpeed), framesPerS, MAX_GIF_FRAMES));
                return StarlCommand.EXIT_USAGE;
            }
            int written;
            try {
                written = Replays.writeGif(run, CannotCreateOutput.parentsOf(gif), wh[0], wh[1], framesPerS, playSpeed);
            } catch (IOException e) {
                throw CannotCreateOutput.writing(gif, e);
            }
            out.println(String.format(Locale.ROOT, "replay: %s (%,d frames, %s times real time, %.1f s)", gif, written,
                    number(playSpeed), written / (double) framesPerS));
        }
        out.flush();
        return 0;
    }

    private static String number(double value) {
        return value == Math.rint(value) && Math.abs(value) < 1e15 ? Long.toString((long) value)
                : String.format(Locale.ROOT, "%.3f", value).replaceFirst("0+$", "");
    }

    private static int[] parseSize(String text) {
        String[] parts = text.split("x");
        try {
            int w = Integer.parseInt(parts[0]);
            int h = Integer.parseInt(parts[1]);
            return parts.length == 2 && w > 0 && h > 0 && w <= 10_000 && h <= 10_000 ? new int[] {w, h} : null;
        } catch (NumberFormatException | ArrayIndexOutOfBoundsException e) {
            return null;
        }
    }
}
