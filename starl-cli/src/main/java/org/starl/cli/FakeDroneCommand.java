package org.starl.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.net.BindException;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.UnknownHostException;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.atomic.AtomicReference;
import org.starl.platforms.fakes.ardrone2.DroneRehearsal;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/**
 * {@code starl fake ardrone2}: a fake AR.Drone 2.0 listening on a loopback address where the
 * drone's driver talks to (AT commands on 5556, navdata on 5554, or other ports). Prints what to
 * put in the robot config, then flies the platform's model until Ctrl-C or SIGTERM, a line per
 * take-off, landing, configuration and watchdog event, the latest flight command and the pose
 * each report period; with {@code --feed}, it also sends its true pose to the robot's feed.
 */
@Command(name = "ardrone2", mixinStandardHelpOptions = true,
        description = {"A fake AR.Drone 2.0 on this machine: listens for AT commands and navdata requests on a "
            + "loopback address, prints the platform for ROBOT.json, and flies like the drone until Ctrl-C."},
        footerHeading = "%nExamples:%n",
        footer = {"  starl fake ardrone2",
            "  starl fake ardrone2 --address 127.0.0.2 --start 1000,1000,0 --feed 9002 --name drone1"},
        exitCodeListHeading = "%nExit codes:%n",
        exitCodeList = {"64:a bad option, an address that is not a loopback one, or a port another program holds",
            "70:a bug",
            "130:stopped by Ctrl-C (143 for SIGTERM)"})
final class FakeDroneCommand implements Callable<Integer> {
    /** The drone's own AT command port. */
    static final int AT_PORT = 5556;
    /** The drone's own navdata port. */
    static final int NAVDATA_PORT = 5554;

    @Option(names = "--address", paramLabel = "ADDRESS", defaultValue = "127.0.0.1",
            description = "the loopback address to listen on (127.0.0.0/8 or ::1; another one for each fake drone on "
                + "the drone's own ports): the config's platform.address (default: ${DEFAULT-VALUE})")
    private String address;

    @Option(names = "--at-port", paramLabel = "PORT", defaultValue = "" + AT_PORT,
            description = "the UDP port of AT commands, 0 for any free one: platform.atPort (default: ${DEFAULT-VALUE})")
    private String atPort;

    @Option(names = "--navdata-port", paramLabel = "PORT", defaultValue = "" + NAVDATA_PORT,
            description = "the UDP port of navdata, 0 for any free one: platform.navdataPort (default: ${DEFAULT-VALUE})")
    private String navdataPort;

    @Option(names = "--start", paramLabel = "X,Y[,Z],HEADING", defaultValue = "0,0,0",
            description = "where the drone starts: mm and degrees counter-clockwise from +x; landed unless Z is given "
                + "above the ground (default: ${DEFAULT-VALUE})")
    private String start;

    @Option(names = "--feed", paramLabel = "[HOST:]PORT", split = ",",
            description = "send the drone's true pose there as position fixes, 20 a second: its robot's positions.port "
                + "(HOST defaults to 127.0.0.1); more, by commas or again, for the other robots, who see it as a neighbour")
    private List<String> feeds = new ArrayList<>();

    @Option(names = "--name", paramLabel = "NAME", defaultValue = "drone0",
            description = "the drone's name in those fixes: the config's positions.name (default: ${DEFAULT-VALUE})")
    private String name;

    @Option(names = "--every", paramLabel = "SECONDS", defaultValue = "1",
            description = "seconds between reports of the latest flight command and the pose (default: ${DEFAULT-VALUE})")
    private double everyS;

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws InterruptedException {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        InetAddress listen = loopback(address);
        List<InetSocketAddress> feedTo = new ArrayList<>();
        for (String feed : feeds) {
            feedTo.add(FakeOptions.feed(feed));
        }
        DroneRehearsal.Options options = new DroneRehearsal.Options(listen, FakeOptions.port("--at-port", atPort, true),
                FakeOptions.port("--navdata-port", navdataPort, true), FakeOptions.start(start, true), feedTo,
                FakeOptions.feedName(name), FakeOptions.everyMicros(everyS));
        CountDownLatch end = new CountDownLatch(1);
        AtomicReference<String> fatal = new AtomicReference<>();
        try (CtrlC ctrlC = CtrlC.onSignal(end::countDown, "starl-fake-ardrone2-stop")) {
            DroneRehearsal rehearsal;
            try {
                rehearsal = DroneRehearsal.start(options, line -> {
                    out.println(line);
                    out.flush();
                }, error -> {
                    fatal.compareAndSet(null, "the fake failed: " + error);
                    end.countDown();
                });
            } catch (BindException e) {
                err.println("starl fake ardrone2: cannot listen on " + e.getMessage() + ": another program (another "
                        + "fake?) holds the port; choose others (--at-port, --navdata-port) or another loopback "
                        + "address (--address 127.0.0.2)");
                return StarlCommand.EXIT_USAGE;
            } catch (IOException e) {
                err.println("starl fake ardrone2: cannot listen on " + listen.getHostAddress() + ": " + e.getMessage());
                return StarlCommand.EXIT_USAGE;
            }
            String host = listen.getHostAddress();
            int at = rehearsal.fake().atPort();
            int navdata = rehearsal.fake().navdataPort();
            out.println("starl fake ardrone2: a fake AR.Drone 2.0 on " + host + ", AT commands on UDP " + at
                    + ", navdata on UDP " + navdata + "; Ctrl-C stops it");
            out.println("in ROBOT.json: \"platform\": {\"name\": \"ardrone2\", \"address\": \"" + host
                    + "\", \"atPort\": " + at + ", \"navdataPort\": " + navdata + "}");
            if (!feedTo.isEmpty()) {
                out.println("its position goes to " + FakeOptions.addresses(feedTo) + " as '" + options.feedName()
                        + "' (the config's positions.port and positions.name)");
            }
            out.flush();
            rehearsal.narrate();
            end.await();
            rehearsal.close();
            String reason = fatal.get();
            if (reason != null) {
                err.println("starl fake ardrone2: " + reason);
                err.flush();
            }
            out.println("starl fake ardrone2: stopped");
            out.flush();
            return reason == null ? StarlCommand.EXIT_OK : StarlCommand.EXIT_INTERNAL;
        }
    }

    /** The address to listen on: an IP literal or localhost, of the loopback range only. */
    private static InetAddress loopback(String text) {
        if (!text.equals("localhost") && !text.matches("[0-9.]+") && !text.contains(":")) {
            throw new FakeOptions.BadOption("--address: expected a loopback IP address (127.0.0.1, 127.0.0.2, ::1), "
                    + "found " + text);
        }
        InetAddress address;
        try {
            address = InetAddress.getByName(text);
        } catch (UnknownHostException e) {
            throw new FakeOptions.BadOption("--address: not an IP address: " + text);
        }
        if (!address.isLoopbackAddress()) {
            throw new FakeOptions.BadOption("--address: " + text + " is not a loopback address (127.0.0.0/8 or ::1): "
                    + "the fake drone listens on this machine only");
        }
        return address;
    }
}
