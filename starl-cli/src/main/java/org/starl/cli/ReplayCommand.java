package org.starl.cli;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import javax.imageio.ImageIO;
import org.starl.sim.check.TraceFormatException;
import org.starl.sim.trace.RecordedRun;
import org.starl.sim.trace.RecordedRunReader;
import org.starl.sim.view.Replays;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** {@code starl replay TRACE.jsonl}: a recorded run in the live view, with a time slider. */
@Command(name = "replay", mixinStandardHelpOptions = true,
        description = "Show a recorded run in the live view, with a time slider; or, with --screenshot, "
                + "write the view at one moment as a PNG without opening a window.")
final class ReplayCommand implements Callable<Integer> {

    @Parameters(paramLabel = "TRACE.jsonl", description = "a trace written by starl sim or starl run")
    private Path traceFile;

    @Option(names = "--screenshot", paramLabel = "FILE.png", description = "write the view at --at to FILE.png")
    private Path screenshot;

    @Option(names = "--at", paramLabel = "S", description = "the moment of --screenshot, seconds (default: the end)")
    private Double atS;

    @Option(names = "--size", paramLabel = "WxH", defaultValue = "900x600",
            description = "the size of --screenshot, pixels (default: ${DEFAULT-VALUE})")
    private String size;

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws IOException, InterruptedException {
        int[] wh = parseSize(size);
        if (wh == null || (atS != null && !(atS >= 0))) {
            spec.commandLine().getErr().println("starl replay: --size is WIDTHxHEIGHT and --at a time >= 0");
            return StarlCommand.EXIT_USAGE;
        }
        if (atS != null && screenshot == null) {
            spec.commandLine().getErr().println("starl replay: --at goes with --screenshot");
            return StarlCommand.EXIT_USAGE;
        }
        RecordedRun run;
        try {
            run = new RecordedRunReader().read(traceFile);
        } catch (TraceFormatException e) {
            spec.commandLine().getErr().println(e.getMessage());
            return StarlCommand.EXIT_BAD_INPUT;
        }
        if (screenshot != null) {
            Headless.ensure();
            Path parent = screenshot.toAbsolutePath().getParent();
            if (parent != null) {
                Files.createDirectories(parent);
            }
            ImageIO.write(Replays.render(run, atS != null ? atS : run.endS(), wh[0], wh[1]), "png", screenshot.toFile());
            spec.commandLine().getOut().println("replay: " + screenshot);
            spec.commandLine().getOut().flush();
            return 0;
        }
        if (java.awt.GraphicsEnvironment.isHeadless()) {
            spec.commandLine().getErr().println("starl replay: no display to open a window on (is DISPLAY set?)");
            return StarlCommand.EXIT_USAGE;
        }
        Replays.show(run);
        return 0;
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
