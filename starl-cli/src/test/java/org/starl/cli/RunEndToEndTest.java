package org.starl.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.FileInputStream;
import java.io.FileOutputStream;
import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.net.DatagramPacket;
import java.net.DatagramSocket;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.TimeUnit;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.starl.platforms.fakes.create.FakeCreate;
import org.starl.platforms.fakes.create.PtyPair;
import org.starl.platforms.irobotcreate.CreateModel;
import org.starl.platforms.irobotcreate.driver.OiMode;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.position.PositionFix;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.testsupport.ReservedPorts;
import org.starl.runtime.time.WallClock;
import org.starl.sim.check.TraceAssertions;

/**
 * Three {@code starl run} processes on 127.0.0.1, each driving a fake Create over a socat
 * pseudo-terminal pair, with a position server fed from the fakes' own models: they run the
 * waypoint race to completion, stop on SIGTERM (wheels stopped, Create passive), and their
 * traces pass the checker.
 */
class RunEndToEndTest {
    static final Path RACE = Path.of("..", "apps", "waypoint-race", "waypoint-race.starl").toAbsolutePath().normalize();
    static final double[][] STARTS = {{500, 500, 0}, {3500, 2500, Math.PI}, {500, 2500, 0}};
    static final String WAYPOINTS = "[[1500, 1000], [2500, 1500], [1500, 2000]]";
    static final int WAYPOINT_COUNT = 3;
    private static final long POSITION_PERIOD_MICROS = 50_000;
    private static final Duration RACE_TIMEOUT = Duration.ofSeconds(45);

    @TempDir
    Path dir;

    @Test
    @Timeout(value = 90, unit = TimeUnit.SECONDS)
    void threeProcessesRaceToTheEndAndTheirTracesPassTheChecker() throws Exception {
        assumeTrue(PtyPair.socatInstalled(), "socat is not installed, so the end-to-end run is skipped "
                + "(apt-get install socat)");
        Path jar = compileRace(dir);
        int n = STARTS.length;
        List<Throwable> errors = Collections.synchronizedList(new ArrayList<>());
        List<PtyPair> ptys = new ArrayList<>();
        List<FakeCreate> fakes = new ArrayList<>();
        List<Process> robots = new ArrayList<>();
        WallClock fakeClock = new WallClock("fake-creates", errors::add);
        WallClock serverClock = new WallClock("position-server", errors::add);
        try (DatagramSocket server = new DatagramSocket()) {
            int[] ports = ReservedPorts.reserve(2 * n);
            List<Path> traces = new ArrayList<>();
            for (int i = 0; i < n; i++) {
                PtyPair pty = PtyPair.open();
                ptys.add(pty);
                FakeCreate fake = new FakeCreate(fakeClock, new CreateModel(CreateModel.Settings.CREATE_1,
                        Pose.of(STARTS[i][0], STARTS[i][1], 0, STARTS[i][2])), RandomSource.seeded(i),
                        new FileInputStream(pty.fakeEnd), new FileOutputStream(pty.fakeEnd));
                fake.startReader("fake-create-reader-" + i);
                fake.start();
                fakes.add(fake);
                Path trace = dir.resolve("robot" + i + ".jsonl");
                traces.add(trace);
                Path config = dir.resolve("robot" + i + ".json");
                Files.writeString(config, config(i, ports, pty.robotEnd, trace));
                robots.add(startRobot(jar, config, dir.resolve("robot" + i + ".log")));
            }
            serverClock.schedulePeriodic(0, POSITION_PERIOD_MICROS, () -> {
                for (int i = 0; i < n; i++) {
                    send(server, fakes.get(i).truePose(), "create" + i, ports[n + i]);
                }
            });
            awaitRaceEnd(traces, robots);
            for (Process robot : robots) {
                robot.destroy();
            }
            for (int i = 0; i < n; i++) {
                assertThat(robots.get(i).waitFor(20, TimeUnit.SECONDS)).as("robot %d stops on SIGTERM", i).isTrue();
            }
            for (int i = 0; i < n; i++) {
                String log = Files.readString(dir.resolve("robot" + i + ".log"));
                assertThat(log).as("robot %d's log", i).contains("first position fix").contains("stopped");
                assertThat(fakes.get(i).mode()).as("robot %d's Create was left passive", i).isEqualTo(OiMode.PASSIVE);
                String text = Files.readString(traces.get(i));
                assertThat(text).as("robot %d's trace ends", i).contains("{\"ev\":\"end\"");
                assertThat(text.indexOf("\"reason\":\"the robot was stopped: interrupted\""))
                        .as("robot %d's trace records when the program stopped, before its end", i)
                        .isPositive().isLessThan(text.indexOf("{\"ev\":\"end\""));
                TraceAssertions.assertSemantics(traces.get(i));
            }
            assertThat(errors).isEmpty();
            keep(dir, "run-end-to-end");
        } finally {
            for (Process robot : robots) {
                robot.destroyForcibly();
            }
            serverClock.close();
            for (FakeCreate fake : fakes) {
                fake.close();
            }
            fakeClock.close();
            for (PtyPair pty : ptys) {
                pty.close();
            }
        }
    }

    /** Copies the run's logs and traces to target/NAME for whoever wants to look at them. */
    static void keep(Path dir, String name) throws IOException {
        Path target = Path.of("target", name);
        Files.createDirectories(target);
        try (var files = Files.list(dir)) {
            for (Path file : (Iterable<Path>) files::iterator) {
                String f = file.getFileName().toString();
                if (f.endsWith(".log") || f.endsWith(".jsonl") || f.endsWith(".json")) {
                    Files.copy(file, target.resolve(f), java.nio.file.StandardCopyOption.REPLACE_EXISTING);
                }
            }
        }
    }

    static Path compileRace(Path dir) {
        Path jar = dir.resolve("waypoint-race.jar");
        StringWriter err = new StringWriter();
        picocli.CommandLine commandLine = StarlCommand.newCommandLine();
        commandLine.setErr(new PrintWriter(err, true));
        commandLine.setOut(new PrintWriter(new StringWriter(), true));
        int code = commandLine.execute("compile", RACE.toString(), "-o", jar.toString());
        assertThat(code).as(err.toString()).isZero();
        return jar;
    }

    /** Robot {@code i}'s config: participants on {@code ports[0..n)} of 127.0.0.1, feeds on {@code ports[n..2n)}. */
    static String config(int i, int[] ports, String device, Path trace) {
        int n = ports.length / 2;
        List<String> participants = new ArrayList<>();
        for (int p = 0; p < n; p++) {
            participants.add("127.0.0.1:" + ports[p]);
        }
        return config(i, participants, ports[n + i], device, trace, WAYPOINTS);
    }

    /** Robot {@code i}'s config with the given participant addresses, feed port and way-points. */
    static String config(int i, List<String> participants, int feedPort, String device, Path trace, String waypoints) {
        return config(i, participants, feedPort, "{\"name\": \"irobot-create\", \"device\": \"" + device + "\"}", trace,
                waypoints, "create" + i);
    }

    /** Robot {@code i}'s config with the given platform object, feed name and the rest. */
    static String config(int i, List<String> participants, int feedPort, String platform, Path trace, String waypoints,
                         String feedName) {
        StringBuilder peers = new StringBuilder();
        for (int p = 0; p < participants.size(); p++) {
            peers.append(p == 0 ? "" : ", ").append('"').append(participants.get(p)).append('"');
        }
        return """
                {
                  "id": %d,
                  "participants": [%s],
                  "groupKey": {"passphrase": "end-to-end test of starl run"},
                  "platform": %s,
                  "positions": {"port": %d, "name": "%s", "staleMs": 500},
                  "world": {"min": [0, 0, 0], "max": [4000, 3000, 3000],
                            "obstacles": [{"type": "box", "min": [2800, 0, 0], "max": [3000, 800, 3000]}]},
                  "inputs": {"waypoints": %s},
                  "trace": "%s"
                }
                """.formatted(i, peers, platform, feedPort, feedName, waypoints, trace);
    }

    static Process startRobot(Path jar, Path config, Path log) throws IOException {
        return startRobot(List.of(), jar, config, log);
    }

    /**
     * Starts {@code starl run} in a new JVM, its command prefixed by {@code prefix} (e.g. ip netns exec NS)
     * and followed by {@code options} of {@code starl run}.
     */
    static Process startRobot(List<String> prefix, Path jar, Path config, Path log, String... options)
            throws IOException {
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        List<String> command = new ArrayList<>(prefix);
        command.addAll(List.of(java, "-cp", System.getProperty("java.class.path"), StarlCommand.class.getName(),
                "run", jar.toString(), "--robot", config.toString()));
        command.addAll(List.of(options));
        return new ProcessBuilder(command).redirectErrorStream(true).redirectOutput(log.toFile()).start();
    }

    static void send(DatagramSocket server, Pose pose, String name, int port) {
        send(server, pose, name, new InetSocketAddress(InetAddress.getLoopbackAddress(), port));
    }

    static void send(DatagramSocket server, Pose pose, String name, InetSocketAddress to) {
        byte[] line = (new PositionFix(name, pose.position(), pose.yawRad()).format() + "\n")
                .getBytes(StandardCharsets.UTF_8);
        try {
            server.send(new DatagramPacket(line, line.length, to));
        } catch (IOException e) {
            throw new IllegalStateException(e);
        }
    }

    /** Waits until every trace shows the last way-point reached: the shared index at the count. */
    static void awaitRaceEnd(List<Path> traces, List<Process> robots) throws Exception {
        awaitSharedIndex(traces, robots, WAYPOINT_COUNT, traces.size());
    }

    /** Waits until {@code howMany} traces show the shared index at {@code value}, failing if a robot exits. */
    static void awaitSharedIndex(List<Path> traces, List<Process> robots, int value, int howMany) {
        Pattern finished = sharedIndex(value);
        await("sharedIndex reaches " + value + " in " + howMany + " traces").atMost(RACE_TIMEOUT)
                .pollInterval(Duration.ofMillis(200)).until(() -> {
                    int seen = 0;
                    for (int i = 0; i < traces.size(); i++) {
                        assertThat(robots.get(i).isAlive()).as("robot %d is running", i).isTrue();
                        Path trace = traces.get(i);
                        seen += Files.exists(trace) && finished.matcher(Files.readString(trace)).find() ? 1 : 0;
                    }
                    return seen >= howMany;
                });
    }

    /** The trace line of the shared index taking {@code value}. */
    static Pattern sharedIndex(int value) {
        return Pattern.compile(String.format(Locale.ROOT,
                "\"name\":\"sharedIndex\",\"owner\":-?\\d+,\"value\":%d\\}", value));
    }
}
