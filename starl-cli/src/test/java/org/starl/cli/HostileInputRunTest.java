package org.starl.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.FileInputStream;
import java.io.FileOutputStream;
import java.io.IOException;
import java.net.DatagramPacket;
import java.net.DatagramSocket;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;
import java.util.function.Predicate;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.starl.platforms.fakes.create.FakeCreate;
import org.starl.platforms.fakes.create.PtyPair;
import org.starl.platforms.irobotcreate.CreateModel;
import org.starl.platforms.irobotcreate.driver.OiMode;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.net.FrameCodec;
import org.starl.runtime.net.GroupKey;
import org.starl.runtime.net.MessageKind;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.testsupport.ReservedPorts;
import org.starl.runtime.time.WallClock;
import org.starl.sim.check.TraceAssertions;
import org.starl.sim.trace.RecordedRun;

/**
 * Hostile input never crashes a robot (issue 17): one {@code starl run} driving a fake Create
 * over a socat pseudo-terminal pair, its peer played by this test, gets a storm of garbage on
 * its UDP port (random bytes, truncated and padded frames, a frame of another group, frames
 * signed with a wrong key, a replayed frame) and on its feed port (malformed lines, random
 * bytes, a fix from a sender not in {@code positions.sources}, a teleporting fix of its own
 * and of a neighbour). Every item is counted exactly in the status line, the summary and the
 * trace's {@code rejected} event, and a {@code doReachAvoid} called after the storm is planned
 * and reaches its target.
 */
class HostileInputRunTest {
    private static final String PASSPHRASE = "end-to-end test of starl run";
    private static final long POSITION_PERIOD_MICROS = 50_000;
    private static final long HEARTBEAT_PERIOD_MICROS = 200_000;
    private static final Duration WAIT = Duration.ofSeconds(45);
    private static final Duration POLL = Duration.ofMillis(100);
    /** What the storm below must add up to, as the status line and the summary write it. */
    private static final String STORM_COUNTS = "rejected: frames 22 (bad 18, key 2, replay 1, other group 1)  "
            + "feed lines 5  fixes 2 implausible (own 1, others 1), datagrams 1 foreign";

    @TempDir
    Path dir;

    @Test
    @Timeout(value = 120, unit = TimeUnit.SECONDS)
    void aStormOfGarbageIsCountedAndTheRobotKeepsPlanningAndReaching() throws Exception {
        assumeTrue(PtyPair.socatInstalled(), "socat is not installed, so the run is skipped (apt-get install socat)");
        Path jar = RunEndToEndTest.compileRace(dir);
        List<Throwable> errors = Collections.synchronizedList(new ArrayList<>());
        WallClock fakeClock = new WallClock("fake-create", errors::add);
        WallClock serverClock = new WallClock("position-server", errors::add);
        PtyPair pty = PtyPair.open();
        FakeCreate fake = null;
        Process robot = null;
        int[] ports = ReservedPorts.reserve(3);
        InetAddress loopback = InetAddress.getByName("127.0.0.1");
        InetSocketAddress robotPort = new InetSocketAddress(loopback, ports[0]);
        InetSocketAddress feedPort = new InetSocketAddress(loopback, ports[2]);
        try (DatagramSocket peer = new DatagramSocket(new InetSocketAddress(loopback, ports[1]));
             DatagramSocket server = new DatagramSocket(new InetSocketAddress(loopback, 0));
             DatagramSocket spoofer = new DatagramSocket(new InetSocketAddress(InetAddress.getByName("127.0.0.2"), 0))) {
            fake = new FakeCreate(fakeClock, new CreateModel(CreateModel.Settings.CREATE_1, Pose.of(500, 500, 0, 0)),
                    RandomSource.seeded(0), new FileInputStream(pty.fakeEnd), new FileOutputStream(pty.fakeEnd));
            fake.startReader("fake-create-reader");
            fake.start();
            Path trace = dir.resolve("robot0.jsonl");
            Path config = dir.resolve("robot0.json");
            Files.writeString(config, config(ports, pty.robotEnd, trace));
            Path log = dir.resolve("robot0.log");
            robot = RunEndToEndTest.startRobot(List.of(), jar, config, log, "--status-every", "1");

            // Robot 1 is this test: its heartbeats, properly signed, keep it heard.
            FrameCodec peerCodec = new FrameCodec(1, GroupKey.fromPassphrase(PASSPHRASE), 1);
            AtomicLong sequence = new AtomicLong(1);
            FakeCreate create = fake;
            serverClock.schedulePeriodic(0, POSITION_PERIOD_MICROS, () ->
                    RunEndToEndTest.send(server, create.truePose(), "create0", feedPort));
            serverClock.schedulePeriodic(0, HEARTBEAT_PERIOD_MICROS, () ->
                    send(peer, peerCodec.encode(MessageKind.HEARTBEAT, sequence.getAndIncrement(), new byte[] {1}),
                            robotPort));
            Process running = robot;
            awaitLog(log, running, text -> text.contains("first position fix"));

            frameStorm(peer, robotPort, peerCodec, sequence);
            feedStorm(server, spoofer, feedPort);

            // The status line counts every item of the storm and hears the peer.
            // A status line with the storm's counts that also hears the peer and has a fix under a second old (any
            // such line: one printed while a thread of the loaded machine stalled may show an older fix).
            String status = awaitLog(log, running, text -> statusLine(text) != null
                    && statusLine(text).contains("peers 1/1") && statusLine(text).contains("fix 0."));
            assertThat(statusLine(status)).contains("peers 1/1").contains("fix 0.");
            // The trace holds the same counts, and what follows them happened after the storm: the
            // call to the second way-point (the robot is still on its way to the first when the
            // storm is counted) is planned, and the robot gets there.
            List<JsonNode> events = awaitTrace(trace, running, lines -> reachedAfterStorm(lines) >= 0);
            int storm = indexOfStormCounts(events);
            int call = indexOf(events, storm, HostileInputRunTest::isCall);
            assertThat(indexOf(events, call, e -> e.path("ev").asText().equals("plan"))).as("a plan after the call")
                    .isPositive();

            robot.destroy();
            assertThat(robot.waitFor(20, TimeUnit.SECONDS)).as("the robot stops on SIGTERM").isTrue();
            String text = Files.readString(log);
            assertThat(text).contains("position fixes are believed only from [127.0.0.1/32]").doesNotContain("Exception");
            assertThat(text.lines().filter(l -> l.contains("summary after"))).as(text).singleElement()
                    .asString().contains(STORM_COUNTS);
            assertThat(fake.mode()).as("the Create was left passive").isEqualTo(OiMode.PASSIVE);

            List<JsonNode> all = readTrace(trace);
            assertThat(all.get(all.size() - 1).path("ev").asText()).isEqualTo("end");
            JsonNode last = all.get(all.size() - 2);
            assertThat(last.path("ev").asText()).isEqualTo("rejected");
            assertThat(counts(last.path("frames"))).containsExactlyInAnyOrderEntriesOf(Map.of(
                    "truncated", 7L, "badMagic", 10L, "unsupportedVersion", 0L, "wrongGroup", 1L, "badLength", 1L,
                    "unknownKind", 0L, "fromSelf", 0L, "badTag", 2L, "replayed", 1L, "malformedPayload", 0L));
            // The transport's own drops (a send that failed, a datagram still queued at the stop)
            // depend on timing, not on the storm: the trace says what the summary says.
            Matcher dropped = Pattern.compile("transport dropped (\\d+)").matcher(text);
            assertThat(last.path("dropped").asLong(-1)).isEqualTo(dropped.find() ? Long.parseLong(dropped.group(1)) : 0);
            assertThat(counts(last.path("feed"))).containsExactlyInAnyOrderEntriesOf(Map.of("malformedLines", 5L,
                    "foreignDatagrams", 1L, "implausibleFixes", 1L, "implausibleNeighbourFixes", 1L,
                    "ignoredBodies", 0L));
            // The readers of the simulator read a trace with these events, and it is as its schema says.
            TraceAssertions.assertSemantics(trace);
            assertThat(TraceSchema.invalidLines(trace)).isEmpty();
            RecordedRun run = RecordedRun.read(trace);
            assertThat(run.endReason()).isEqualTo("interrupted");
            assertThat(errors).isEmpty();
            RunEndToEndTest.keep(dir, "hostile-input-run");
        } finally {
            if (robot != null) {
                robot.destroyForcibly();
            }
            serverClock.close();
            if (fake != null) {
                fake.close();
            }
            fakeClock.close();
            pty.close();
        }
    }

    /**
     * 22 datagrams to the robot's UDP port: 10 random ones that are not StarL frames, 5 too
     * short to be any, 2 truncated frames and 1 padded one, 1 of another group, 2 signed with
     * a wrong key, and an authentic frame sent twice (the second is a replay).
     */
    private static void frameStorm(DatagramSocket peer, InetSocketAddress to, FrameCodec codec, AtomicLong sequence) {
        RandomSource random = RandomSource.seeded(17);
        for (int i = 0; i < 10; i++) {
            byte[] junk = randomBytes(random, 40 + random.nextInt(160));
            junk[0] = 0; // never the magic "SL"
            send(peer, junk, to);
        }
        for (int i = 0; i < 5; i++) {
            send(peer, randomBytes(random, 1 + random.nextInt(FrameCodec.OVERHEAD_BYTES - 1)), to);
        }
        byte[] frame = codec.encode(MessageKind.HEARTBEAT, sequence.getAndIncrement(), new byte[] {1});
        send(peer, Arrays.copyOf(frame, 20), to);
        send(peer, Arrays.copyOf(frame, frame.length - 1), to);
        send(peer, Arrays.copyOf(frame, frame.length + 1), to);
        send(peer, new FrameCodec(2, GroupKey.fromPassphrase(PASSPHRASE), 1)
                .encode(MessageKind.HEARTBEAT, sequence.getAndIncrement(), new byte[] {1}), to);
        FrameCodec wrongKey = new FrameCodec(1, GroupKey.fromPassphrase("not the lab's secret"), 1);
        for (int i = 0; i < 2; i++) {
            send(peer, wrongKey.encode(MessageKind.HEARTBEAT, sequence.getAndIncrement(), new byte[] {1}), to);
        }
        byte[] authentic = codec.encode(MessageKind.HEARTBEAT, sequence.getAndIncrement(), new byte[] {1});
        send(peer, authentic, to);
        send(peer, authentic, to);
    }

    /**
     * To the feed: 4 malformed lines and a datagram of random bytes (5 lines), a fix from a
     * sender not believed, a fix of this robot 3.7 m from where it is, and a neighbour that jumps 3.5 m.
     */
    private static void feedStorm(DatagramSocket server, DatagramSocket spoofer, InetSocketAddress to) {
        send(server, "garbage\ncreate0 1 2\ncreate0 NaN 0 0 0\ncreate0 1 2 3 x\n".getBytes(StandardCharsets.UTF_8), to);
        byte[] noise = randomBytes(RandomSource.seeded(3), 64);
        for (int i = 0; i < noise.length; i++) {
            noise[i] |= (byte) 0x80; // no newline, no blank: one line that is not a fix
        }
        send(server, noise, to);
        send(spoofer, "create0 3900 2900 0 0\n".getBytes(StandardCharsets.UTF_8), to);
        send(server, "create0 3900 2900 0 0\n".getBytes(StandardCharsets.UTF_8), to);
        send(server, "create1 3700 2700 0 0\n".getBytes(StandardCharsets.UTF_8), to);
        send(server, "create1 200 2700 0 0\n".getBytes(StandardCharsets.UTF_8), to);
    }

    private static String config(int[] ports, String device, Path trace) {
        return """
                {
                  "id": 0,
                  "participants": ["127.0.0.1:%d", "127.0.0.1:%d"],
                  "groupKey": {"passphrase": "%s"},
                  "platform": {"name": "irobot-create", "device": "%s"},
                  "positions": {"port": %d, "name": "create0", "staleMs": 500, "sources": ["127.0.0.1/32"]},
                  "world": {"min": [0, 0, 0], "max": [4000, 3000, 3000]},
                  "inputs": {"waypoints": %s},
                  "trace": "%s"
                }
                """.formatted(ports[0], ports[1], PASSPHRASE, device, ports[2], RunEndToEndTest.WAYPOINTS, trace);
    }

    /** The last status line of {@code log} that shows the whole storm, or null. */
    private static String statusLine(String log) {
        String found = null;
        for (String line : log.lines().toList()) {
            if (line.contains(" t=") && line.contains(STORM_COUNTS)) {
                found = line;
            }
        }
        return found;
    }

    /** The first {@code rejected} event with the storm's counts, or -1. */
    private static int indexOfStormCounts(List<JsonNode> events) {
        return indexFrom(events, 0, e -> e.path("ev").asText().equals("rejected")
                && e.path("frames").path("badMagic").asLong() == 10 && e.path("frames").path("replayed").asLong() == 1
                && e.path("feed").path("implausibleNeighbourFixes").asLong() == 1
                && e.path("feed").path("foreignDatagrams").asLong() == 1);
    }

    /** The index of the {@code done} of the call to the second way-point, made after the storm was counted, or -1. */
    private static int reachedAfterStorm(List<JsonNode> events) {
        int call = indexOf(events, indexOfStormCounts(events), HostileInputRunTest::isCall);
        return indexOf(events, call, e -> e.path("ev").asText().equals("flags") && e.path("done").asBoolean());
    }

    /** A doReachAvoid to the second way-point, (2500, 1500). */
    private static boolean isCall(JsonNode event) {
        return event.path("ev").asText().equals("reachavoid") && event.path("target").path("x").asDouble() == 2500
                && event.path("target").path("y").asDouble() == 1500;
    }

    /** The index of the first event after {@code after} that matches, or -1 (also if {@code after} is -1 for "none"). */
    private static int indexOf(List<JsonNode> events, int after, Predicate<JsonNode> match) {
        return indexFrom(events, after < 0 ? Integer.MAX_VALUE : after + 1, match);
    }

    private static int indexFrom(List<JsonNode> events, int from, Predicate<JsonNode> match) {
        for (int i = from; i < events.size(); i++) {
            if (match.test(events.get(i))) {
                return i;
            }
        }
        return -1;
    }

    private static Map<String, Long> counts(JsonNode object) {
        Map<String, Long> counts = new java.util.LinkedHashMap<>();
        object.fields().forEachRemaining(field -> counts.put(field.getKey(), field.getValue().asLong()));
        return counts;
    }

    private static byte[] randomBytes(RandomSource random, int length) {
        byte[] bytes = new byte[length];
        for (int i = 0; i < length; i++) {
            bytes[i] = (byte) random.nextInt(256);
        }
        return bytes;
    }

    private static void send(DatagramSocket socket, byte[] data, InetSocketAddress to) {
        try {
            socket.send(new DatagramPacket(data, data.length, to));
        } catch (IOException e) {
            throw new IllegalStateException(e);
        }
    }

    /** Polls the log until {@code ready} holds of it (bounded), failing if the robot exits. */
    private static String awaitLog(Path log, Process robot, Predicate<String> ready) {
        return await("the robot's log").atMost(WAIT).pollInterval(POLL).until(() -> {
            String text = Files.exists(log) ? Files.readString(log) : "";
            if (!ready.test(text)) {
                assertThat(robot.isAlive()).as("the robot is running; its log:%n%s", text).isTrue();
            }
            return text;
        }, ready);
    }

    /** Polls the trace until {@code ready} holds of its events (bounded), failing if the robot exits. */
    private static List<JsonNode> awaitTrace(Path trace, Process robot, Predicate<List<JsonNode>> ready) {
        return await("the robot's trace").atMost(WAIT).pollInterval(POLL).until(() -> {
            List<JsonNode> events = Files.exists(trace) ? readTrace(trace) : List.of();
            if (!ready.test(events)) {
                assertThat(robot.isAlive()).as("the robot is running").isTrue();
            }
            return events;
        }, ready);
    }

    /** The trace's complete lines (a line being written is left for the next poll). */
    private static List<JsonNode> readTrace(Path trace) throws IOException {
        ObjectMapper mapper = new ObjectMapper();
        String text = Files.readString(trace);
        int end = text.lastIndexOf('\n');
        List<JsonNode> events = new ArrayList<>();
        for (String line : text.substring(0, end + 1).lines().toList()) {
            if (!line.isBlank()) {
                events.add(mapper.readTree(line));
            }
        }
        return events;
    }
}
