package org.starl.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.nio.channels.DatagramChannel;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.starl.platforms.fakes.create.PtyPair;
import org.starl.runtime.testsupport.ReservedPorts;

/**
 * {@code starl fake create --pty} and {@code starl fake ardrone2} as a user runs them: each in a
 * process of its own, the device or address it prints put in a robot config, {@code starl run}
 * driving it with the fake's own position feed; the fake's lines show the robot driven, and both
 * stop cleanly on SIGTERM. Bad options and a busy port are one clear line each.
 */
class FakeCommandTest {
    private static final Duration START = Duration.ofSeconds(30);
    private static final Duration DRIVEN = Duration.ofSeconds(60);
    private static final Pattern CREATE_DEVICE = Pattern.compile("\"device\": \"([^\"]+)\"");
    private static final Pattern DRONE_PORTS = Pattern.compile("\"atPort\": (\\d+), \"navdataPort\": (\\d+)");
    private static final Pattern DRIVE = Pattern.compile("drive: left (-?\\d+) mm/s, right (-?\\d+) mm/s");
    private static final Pattern POSE = Pattern.compile("pose x (-?\\d+) y (-?\\d+) z (-?\\d+) mm");

    @TempDir
    Path dir;

    private final List<Process> processes = new ArrayList<>();

    @AfterEach
    void killWhatIsLeft() {
        for (Process process : processes) {
            process.destroyForcibly();
        }
    }

    @Test
    @Timeout(value = 120, unit = TimeUnit.SECONDS)
    void starlRunDrivesTheFakeCreateOnItsPseudoTerminal() throws Exception {
        assumeTrue(PtyPair.socatInstalled(), "socat is not installed, so the fake Create is skipped "
                + "(apt-get install socat)");
        Path jar = RunEndToEndTest.compileRace(dir);
        int[] ports = ReservedPorts.reserve(2);
        Path link = dir.resolve("create0");
        Path fakeLog = dir.resolve("fake.log");
        Process fake = starl(fakeLog, "fake", "create", "--pty", "--link", link.toString(), "--start", "500,500,0",
                "--feed", String.valueOf(ports[1]), "--name", "create0", "--every", "0.2");
        String device = awaitMatch(fakeLog, CREATE_DEVICE, fake).group(1);
        assertThat(device).isEqualTo(link.toString());
        assertThat(link).exists();

        Path trace = dir.resolve("robot0.jsonl");
        Path config = Files.writeString(dir.resolve("robot0.json"), RunEndToEndTest.config(0,
                List.of("127.0.0.1:" + ports[0]), ports[1], "{\"name\": \"irobot-create\", \"device\": \"" + device + "\"}",
                trace, "[[1500, 1000]]", "create0"));
        Path robotLog = dir.resolve("robot0.log");
        Process robot = RunEndToEndTest.startRobot(jar, config, robotLog);
        processes.add(robot);

        await().atMost(DRIVEN).pollInterval(Duration.ofMillis(200)).untilAsserted(() -> {
            assertThat(robot.isAlive()).as("starl run is running: " + Files.readString(robotLog)).isTrue();
            String log = Files.readString(fakeLog);
            assertThat(log).contains("mode off -> passive").contains("mode passive -> safe");
            assertThat(fastestWheel(log)).as("a drive command moved the wheels").isGreaterThan(50);
            assertThat(farthestFrom(log, 500, 500)).as("the Create moved from its start").isGreaterThan(300);
        });
        assertThat(Files.readString(robotLog)).contains("first position fix");

        robot.destroy();
        assertThat(robot.waitFor(20, TimeUnit.SECONDS)).as("starl run stops on SIGTERM").isTrue();
        await().atMost(START).pollInterval(Duration.ofMillis(100))
                .until(() -> Files.readString(fakeLog).contains("mode safe -> passive"));
        assertThat(Files.readString(robotLog)).contains("stopped");

        fake.destroy();
        assertThat(fake.waitFor(20, TimeUnit.SECONDS)).as("the fake stops on SIGTERM").isTrue();
        assertThat(Files.readString(fakeLog)).contains("starl fake create: stopped").doesNotContain("Exception");
        assertThat(link).as("socat removes the link").doesNotExist();
        RunEndToEndTest.keep(dir, "fake-create");
    }

    @Test
    @Timeout(value = 120, unit = TimeUnit.SECONDS)
    void starlRunFliesTheFakeDroneOnLoopback() throws Exception {
        Path jar = RunEndToEndTest.compileRace(dir);
        int[] ports = ReservedPorts.reserve(2);
        Path fakeLog = dir.resolve("fake.log");
        Process fake = starl(fakeLog, "fake", "ardrone2", "--address", "127.0.0.1", "--at-port", "0",
                "--navdata-port", "0", "--start", "500,500,0", "--feed", "127.0.0.1:" + ports[1], "--name", "drone0",
                "--every", "0.2");
        Matcher droneAt = awaitMatch(fakeLog, DRONE_PORTS, fake);
        String platform = "{\"name\": \"ardrone2\", \"address\": \"127.0.0.1\", \"atPort\": " + droneAt.group(1)
                + ", \"navdataPort\": " + droneAt.group(2) + "}";
        Path trace = dir.resolve("drone0.jsonl");
        Path config = Files.writeString(dir.resolve("drone0.json"), RunEndToEndTest.config(0,
                List.of("127.0.0.1:" + ports[0]), ports[1], platform, trace, "[[1500, 1000, 1000]]", "drone0"));
        Path robotLog = dir.resolve("drone0.log");
        Process robot = RunEndToEndTest.startRobot(jar, config, robotLog);
        processes.add(robot);

        await().atMost(DRIVEN).pollInterval(Duration.ofMillis(200)).untilAsserted(() -> {
            assertThat(robot.isAlive()).as("starl run is running: " + Files.readString(robotLog)).isTrue();
            String log = Files.readString(fakeLog);
            assertThat(log).contains("a client woke the navdata").contains("config general:navdata_demo = TRUE")
                    .contains("flight landed -> taking off").contains("fly: roll");
            assertThat(farthestFrom(log, 500, 500)).as("the drone flew from its start").isGreaterThan(300);
        });
        assertThat(Files.readString(robotLog)).contains("first position fix");

        robot.destroy();
        assertThat(robot.waitFor(20, TimeUnit.SECONDS)).as("starl run stops on SIGTERM").isTrue();
        await().atMost(START).pollInterval(Duration.ofMillis(100))
                .until(() -> Files.readString(fakeLog).contains("flight landing -> landed"));

        fake.destroy();
        assertThat(fake.waitFor(20, TimeUnit.SECONDS)).as("the fake stops on SIGTERM").isTrue();
        assertThat(Files.readString(fakeLog)).contains("starl fake ardrone2: stopped").doesNotContain("Exception");
        RunEndToEndTest.keep(dir, "fake-ardrone2");
    }

    @Test
    void aBusyPortIsOneLineNamingItAndAUsageError() throws IOException {
        try (DatagramChannel holder = DatagramChannel.open()) {
            holder.bind(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0));
            int busy = ((InetSocketAddress) holder.getLocalAddress()).getPort();
            CliRun run = CliRun.of("fake", "ardrone2", "--at-port", "0", "--navdata-port", String.valueOf(busy));
            assertThat(run.exitCode()).isEqualTo(StarlCommand.EXIT_USAGE);
            assertThat(run.err()).isEqualTo("starl fake ardrone2: cannot listen on UDP 127.0.0.1:" + busy
                    + " (navdata): Address already in use: another program (another fake?) holds the port; choose "
                    + "others (--at-port, --navdata-port) or another loopback address (--address 127.0.0.2)\n");
            assertThat(run.out()).isEmpty();
        }
    }

    @Test
    void badOptionsAreOneClearLineEach() {
        assertUsage(CliRun.of("fake"), "starl fake: name the robot to play: starl fake create --pty, or starl fake ardrone2");
        assertUsage(CliRun.of("fake", "create"),
                "starl fake create: --pty is needed: the fake Create is reached over a pseudo-terminal");
        assertUsage(CliRun.of("fake", "create", "--pty", "--start", "1,2"),
                "starl fake create: --start: expected X,Y,HEADING (mm and degrees), found 1,2");
        assertUsage(CliRun.of("fake", "create", "--pty", "--feed", "localhost:99999"),
                "starl fake create: --feed: expected a port 1..65535, found 99999");
        assertUsage(CliRun.of("fake", "create", "--pty", "--every", "0"),
                "starl fake create: --every: expected seconds in 0.1..3600, was 0.0");
        assertUsage(CliRun.of("fake", "ardrone2", "--address", "10.1.2.3"),
                "starl fake ardrone2: --address: 10.1.2.3 is not a loopback address (127.0.0.0/8 or ::1): the fake "
                        + "drone listens on this machine only");
        assertUsage(CliRun.of("fake", "ardrone2", "--address", "drone.lab"),
                "starl fake ardrone2: --address: expected a loopback IP address (127.0.0.1, 127.0.0.2, ::1), found "
                        + "drone.lab");
        assertUsage(CliRun.of("fake", "ardrone2", "--at-port", "five"),
                "starl fake ardrone2: --at-port: expected a port 0..65535, found five");
        assertUsage(CliRun.of("fake", "ardrone2", "--name", "two words"),
                "starl fake ardrone2: --name: the feed's name of the robot is one word, was 'two words'");
        CliRun unknown = CliRun.of("fake", "create", "--pty", "--speed", "3");
        assertThat(unknown.exitCode()).isEqualTo(StarlCommand.EXIT_USAGE);
        assertThat(unknown.err()).startsWith("Unknown options: '--speed', '3'");
    }

    private static void assertUsage(CliRun run, String line) {
        assertThat(run.exitCode()).as(run.err()).isEqualTo(StarlCommand.EXIT_USAGE);
        assertThat(run.err()).isEqualTo(line + "\n");
        assertThat(run.out()).isEmpty();
    }

    /** Starts {@code starl ARGS} in a new JVM, its output (both streams) to {@code log}. */
    private Process starl(Path log, String... args) throws IOException {
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        List<String> command = new ArrayList<>(List.of(java, "-cp", System.getProperty("java.class.path"),
                StarlCommand.class.getName()));
        command.addAll(List.of(args));
        Process process = new ProcessBuilder(command).redirectErrorStream(true).redirectOutput(log.toFile()).start();
        processes.add(process);
        return process;
    }

    /** Waits until {@code log} holds a match of {@code pattern}, the process still running. */
    private static Matcher awaitMatch(Path log, Pattern pattern, Process process) {
        return await().atMost(START).pollInterval(Duration.ofMillis(100)).until(() -> {
            String text = Files.readString(log);
            assertThat(process.isAlive()).as("the fake is running: " + text).isTrue();
            Matcher matcher = pattern.matcher(text);
            return matcher.find() ? matcher : null;
        }, found -> found != null);
    }

    /** The fastest wheel speed of the drive lines, mm/s. */
    private static int fastestWheel(String log) {
        int fastest = 0;
        Matcher drive = DRIVE.matcher(log);
        while (drive.find()) {
            fastest = Math.max(fastest, Math.max(Math.abs(Integer.parseInt(drive.group(1))),
                    Math.abs(Integer.parseInt(drive.group(2)))));
        }
        return fastest;
    }

    /** How far from (x, y) the farthest pose line lies, mm. */
    private static double farthestFrom(String log, double x, double y) {
        double farthest = 0;
        Matcher pose = POSE.matcher(log);
        while (pose.find()) {
            farthest = Math.max(farthest, Math.hypot(Integer.parseInt(pose.group(1)) - x,
                    Integer.parseInt(pose.group(2)) - y));
        }
        return farthest;
    }
}
