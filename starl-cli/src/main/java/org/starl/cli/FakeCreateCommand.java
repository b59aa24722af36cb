package org.starl.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.net.InetSocketAddress;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicReference;
import org.starl.platforms.fakes.create.CreateRehearsal;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/**
 * {@code starl fake create --pty}: a fake iRobot Create on a pseudo-terminal. Prints the device
 * to put in the robot config, then plays the Create (the Open Interface, the platform's model)
 * until Ctrl-C or SIGTERM, a line per mode change, the latest drive command and the pose each
 * report period; with {@code --feed}, it also sends its true pose to the robot's position feed.
 */
@Command(name = "create", mixinStandardHelpOptions = true,
        description = {"A fake iRobot Create on a pseudo-terminal (made with socat): prints the device for ROBOT.json, "
            + "then answers the Open Interface and moves like a Create until Ctrl-C."},
        footerHeading = "%nExamples:%n",
        footer = {"  starl fake create --pty",
            "  starl fake create --pty --link /tmp/create0 --start 500,500,0 --feed 9001 --name create0"},
        exitCodeListHeading = "%nExit codes:%n",
        exitCodeList = {"64:a bad option (--pty missing, a bad --start, --feed or --every)",
            "70:the pseudo-terminal failed while running (socat ended), or a bug",
            "73:the pseudo-terminal cannot be made (socat missing or failing, --link cannot be written)",
            "130:stopped by Ctrl-C (143 for SIGTERM)"})
final class FakeCreateCommand implements Callable<Integer> {
    /** How long after socat ends a signal may still come that explains it. */
    private static final long SIGNAL_GRACE_S = 3;

    @Option(names = "--pty", description = "make a pseudo-terminal pair and play the Create on it (needed: the one "
            + "way the fake is reached today)")
    private boolean pty;

    @Option(names = "--link", paramLabel = "PATH", description = "also name the robot's end PATH (a symbolic link, "
            + "removed at the end), a device name that stays the same from one rehearsal to the next")
    private String link;

    @Option(names = "--start", paramLabel = "X,Y,HEADING", defaultValue = "0,0,0",
            description = "where the Create starts: mm, mm, degrees counter-clockwise from +x (default: ${DEFAULT-VALUE})")
    private String start;

    @Option(names = "--feed", paramLabel = "[HOST:]PORT", split = ",",
            description = "send the Create's true pose there as position fixes, 20 a second: its robot's positions.port "
                + "(HOST defaults to 127.0.0.1); more, by commas or again, for the other robots, who see it as a neighbour")
    private List<String> feeds = new ArrayList<>();

    @Option(names = "--name", paramLabel = "NAME", defaultValue = "create0",
            description = "the Create's name in those fixes: the config's positions.name (default: ${DEFAULT-VALUE})")
    private String name;

    @Option(names = "--every", paramLabel = "SECONDS", defaultValue = "1",
            description = "seconds between reports of the latest drive command and the pose (default: ${DEFAULT-VALUE})")
    private double everyS;

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws InterruptedException {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        if (!pty) {
            err.println("starl fake create: --pty is needed: the fake Create is reached over a pseudo-terminal");
            return StarlCommand.EXIT_USAGE;
        }
        List<InetSocketAddress> feedTo = new ArrayList<>();
        for (String feed : feeds) {
            feedTo.add(FakeOptions.feed(feed));
        }
        CreateRehearsal.Options options = new CreateRehearsal.Options(FakeOptions.start(start, false), link, feedTo,
                FakeOptions.feedName(name), FakeOptions.everyMicros(everyS));
        CountDownLatch end = new CountDownLatch(1);
        AtomicReference<String> fatal = new AtomicReference<>();
        try (CtrlC ctrlC = CtrlC.onSignal(end::countDown, "starl-fake-create-stop")) {
            CreateRehearsal rehearsal;
            try {
                rehearsal = CreateRehearsal.start(options, line -> {
                    out.println(line);
                    out.flush();
                }, error -> {
                    fatal.compareAndSet(null, "the fake failed: " + error);
                    end.countDown();
                });
            } catch (IOException e) {
                err.println("starl fake create: cannot make the pseudo-terminal: " + e.getMessage());
                return StarlCommand.EXIT_CANNOT_CREATE;
            }
            String device = rehearsal.robotDevice();
            out.println("starl fake create: a fake Create on " + device + "; Ctrl-C stops it");
            out.println("in ROBOT.json: \"platform\": {\"name\": \"irobot-create\", \"device\": \"" + device + "\"}");
            if (!feedTo.isEmpty()) {
                out.println("its position goes to " + FakeOptions.addresses(feedTo) + " as '" + options.feedName()
                        + "' (the config's positions.port and positions.name)");
            }
            out.flush();
            rehearsal.narrate();
            while (!end.await(1, TimeUnit.SECONDS)) {
                String problem = rehearsal.problem();
                // Ctrl-C reaches socat too, and it may end before this JVM's hook runs: a signal
                // that follows within the grace is the user stopping the fake, not a failure.
                if (problem != null && !end.await(SIGNAL_GRACE_S, TimeUnit.SECONDS)) {
                    fatal.compareAndSet(null, problem);
                    break;
                }
            }
            rehearsal.close();
            String reason = fatal.get();
            if (reason != null) {
                err.println("starl fake create: " + reason);
                err.flush();
            }
            out.println("starl fake create: stopped");
            out.flush();
            return reason == null ? StarlCommand.EXIT_OK : StarlCommand.EXIT_INTERNAL;
        }
    }
}
