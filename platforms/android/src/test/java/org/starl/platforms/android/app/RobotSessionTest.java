package org.starl.platforms.android.app;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.awaitility.Awaitility.await;

import java.io.File;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.io.PipedInputStream;
import java.io.PipedOutputStream;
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
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.starl.platforms.android.PhoneConfig;
import org.starl.platforms.fakes.create.FakeCreate;
import org.starl.platforms.irobotcreate.CreateModel;
import org.starl.platforms.irobotcreate.driver.OiMode;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.position.PositionFix;
import org.starl.runtime.program.AppContext;
import org.starl.runtime.program.Block;
import org.starl.runtime.program.ProgramFactory;
import org.starl.runtime.program.StarlProgram;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.testsupport.ReservedPorts;
import org.starl.runtime.time.WallClock;

/**
 * The app's logic without the phone: two robots, each a {@link RobotSession} whose Bluetooth
 * link is a pair of pipes to a fake Create, configs given as the app gets them (text without
 * {@code program}), fixes from the fakes' own models over UDP. Robot 0 drives to its
 * way-point; its status tells the fix age, the flags, the peer it hears and its last line; Stop
 * leaves its Create still and passive and ends its trace.
 */
class RobotSessionTest {
    private static final String PROGRAM = ReachFirstInput.class.getName();

    @TempDir
    Path dir;

    @Test
    @Timeout(value = 60, unit = TimeUnit.SECONDS)
    void drivesTheCreateToItsWaypointTellsItsStateAndStopsItPassive() throws Exception {
        List<Throwable> errors = Collections.synchronizedList(new ArrayList<>());
        int[] ports = ReservedPorts.reserve(4);
        WallClock fakeClock = new WallClock("fake-creates", errors::add);
        WallClock server = new WallClock("position-server", errors::add);
        List<FakeCreate> fakes = new ArrayList<>();
        List<RobotSession> sessions = new ArrayList<>();
        List<String> log = Collections.synchronizedList(new ArrayList<>());
        double[][] starts = {{500, 500}, {3000, 2500}};
        String[] waypoints = {"1200,800", "3000,2500"};
        try (DatagramSocket socket = new DatagramSocket()) {
            for (int i = 0; i < 2; i++) {
                PipedInputStream fromCreate = new PipedInputStream(1 << 16);
                PipedOutputStream createOut = new PipedOutputStream(fromCreate);
                PipedInputStream toCreateIn = new PipedInputStream(1 << 16);
                PipedOutputStream toCreate = new PipedOutputStream(toCreateIn);
                FakeCreate fake = new FakeCreate(fakeClock, new CreateModel(CreateModel.Settings.CREATE_1,
                        Pose.of(starts[i][0], starts[i][1], 0, 0)), RandomSource.seeded(i), toCreateIn, createOut);
                fake.startReader("fake-reader-" + i);
                fake.start();
                fakes.add(fake);
                List<String> addresses = new ArrayList<>();
                RobotSession session = new RobotSession(address -> {
                    addresses.add(address);
                    return pipes(fromCreate, toCreate);
                }, dir.resolve("robot" + i).toFile(), log::add);
                sessions.add(session);
                PhoneConfig config = ConfigText.parse(config(i, ports, waypoints[i]), PROGRAM, dir.toFile());
                assertThat(config.program()).isEqualTo(PROGRAM);
                session.start(config, ProgramFactory.ofClass(ReachFirstInput.class));
                assertThat(addresses).containsExactly("00:06:66:4A:1B:2" + i);
                assertThat(session.status().state()).isEqualTo(RobotStatus.State.WAITING_FOR_FIX);
                assertThat(StatusText.title(session.status())).isEqualTo("Robot " + i + ": waiting for the first position fix");
                assertThat(StatusText.lines(session.status())).contains("position: no fix yet");
            }
            server.schedulePeriodic(0, 50_000, () -> {
                StringBuilder lines = new StringBuilder();
                for (int i = 0; i < 2; i++) {
                    Pose pose = fakes.get(i).truePose();
                    lines.append(new PositionFix("create" + i, pose.position(), pose.yawRad()).format()).append('\n');
                }
                byte[] datagram = lines.toString().getBytes(StandardCharsets.UTF_8);
                for (int i = 0; i < 2; i++) {
                    try {
                        socket.send(new DatagramPacket(datagram, datagram.length,
                                new InetSocketAddress(InetAddress.getLoopbackAddress(), ports[2 + i])));
                    } catch (IOException e) {
                        errors.add(e);
                    }
                }
            });
            RobotSession robot0 = sessions.get(0);
            await("robot 0 is done and hears robot 1").atMost(Duration.ofSeconds(40))
                    .until(() -> robot0.status().done() && robot0.status().peersHeard() == 1);
            assertThat(fakes.get(0).truePose().position().planarDistance(ItemPosition.of(1200, 800)))
                    .isLessThan(150);
            // A status of a fresh fix: the feed's thread may have stalled a moment on a loaded machine, so wait for one.
            RobotStatus running = await("a status with a fresh fix").atMost(Duration.ofSeconds(5))
                    .until(robot0::status, s -> s.fixAgeMs() >= 0 && s.fixAgeMs() <= 400);
            assertThat(running.state()).isEqualTo(RobotStatus.State.RUNNING);
            assertThat(StatusText.title(running)).isEqualTo("Robot 0: running");
            assertThat(StatusText.lines(running)).contains("flags: done", "peers heard: 1 of 1")
                    .anyMatch(line -> line.matches("position: fix \\d+ ms ago"));

            robot0.stop("stopped from the phone");
            await("robot 0's Create is left passive").atMost(Duration.ofSeconds(5))
                    .until(() -> fakes.get(0).mode() == OiMode.PASSIVE);
            // Where it stopped: the fake has read the stop by now, which comes before the passive command on the wire.
            Pose stopped = fakes.get(0).truePose();
            await("robot 0's Create stays still").during(Duration.ofMillis(300)).atMost(Duration.ofSeconds(1))
                    .until(() -> fakes.get(0).truePose().position().planarDistance(stopped.position()) < 1);
            assertThat(robot0.status().state()).isEqualTo(RobotStatus.State.STOPPED);
            assertThat(StatusText.title(robot0.status())).isEqualTo("Robot 0: stopped");
            assertThat(robot0.status().lastLine()).isEqualTo("stopped: the Create is passive");

            File trace = robot0.traceFile();
            assertThat(trace).isEqualTo(dir.resolve("robot0/robot0.jsonl").toFile());
            TraceFiles shared = new TraceFiles(dir.resolve("robot0").toFile());
            assertThat(shared.file(shared.uriPath(trace))).as("the Share button's file").isEqualTo(trace);
            assertThat(shared.lastRun()).isEqualTo(trace);
            List<String> lines = Files.readAllLines(trace.toPath());
            assertThat(lines.get(0)).startsWith("{\"ev\":\"meta\",\"format\":\"starl-trace/1\","
                    + "\"scenario\":\"starl-android robot 0\",\"seed\":0,\"robots\":[{\"id\":0,\"platform\":\"irobot-create\"");
            assertThat(lines.get(lines.size() - 1)).matches("\\{\"ev\":\"end\",\"t\":[0-9.]+,\"reason\":\"stopped from the phone\"}");
            assertThat(lines).anyMatch(l -> l.startsWith("{\"ev\":\"pos\",\"t\":"))
                    .anyMatch(l -> l.matches("\\{\"ev\":\"flags\",.*\"active\":false,\"done\":true,\"failed\":false}"))
                    .anyMatch(l -> l.contains("\"ev\":\"log\"") && l.contains("first position fix: the program starts"));
        } finally {
            server.close();
            for (RobotSession session : sessions) {
                session.stop("test over");
            }
        }
        assertThat(fakes.get(1).mode()).isEqualTo(OiMode.PASSIVE);
        assertThat(errors).isEmpty();
        for (FakeCreate fake : fakes) {
            fake.close();
        }
        fakeClock.close();
    }

    @Test
    void aCreateThatCannotBeReachedFailsTheSessionSayingWhy() throws Exception {
        RobotSession session = new RobotSession(address -> {
            throw new IOException("cannot connect to " + address + " over SPP: read failed, socket might closed");
        }, dir.toFile(), line -> { });
        PhoneConfig config = ConfigText.parse(config(0, ReservedPorts.reserve(4), "1200,800"), PROGRAM, dir.toFile());
        assertThatThrownBy(() -> session.start(config, ProgramFactory.ofClass(ReachFirstInput.class)))
                .hasMessageContaining("cannot connect to 00:06:66:4A:1B:20");
        RobotStatus status = session.status();
        assertThat(status.state()).isEqualTo(RobotStatus.State.FAILED);
        assertThat(status.live()).isFalse();
        assertThat(StatusText.title(status)).isEqualTo("Robot 0: failed, stopped");
        assertThat(StatusText.text(status)).endsWith("last: cannot connect to 00:06:66:4A:1B:20 over SPP: read failed, "
                + "socket might closed");
        assertThat(session.traceFile()).isNull();
    }

    /** Robot {@code i} of two on loopback: UDP on ports[0..2), feeds on ports[2..4); no program key. */
    static String config(int i, int[] ports, String waypoint) {
        return "{\"id\": " + i + ",\n"
                + " \"participants\": [\"127.0.0.1:" + ports[0] + "\", \"127.0.0.1:" + ports[1] + "\"],\n"
                + " \"groupKey\": {\"passphrase\": \"lab key\"},\n"
                + " \"bluetooth\": \"00:06:66:4A:1B:2" + i + "\",\n"
                + " \"positions\": {\"port\": " + ports[2 + i] + ", \"name\": \"create" + i + "\"},\n"
                + " \"world\": {\"min\": [0, 0, 0], \"max\": [4000, 3000, 0]},\n"
                + " \"inputs\": {\"waypoints\": [[" + waypoint + "]]}}\n";
    }

    private static RobotSession.CreateLink pipes(InputStream in, OutputStream out) {
        return new RobotSession.CreateLink() {
            @Override
            public InputStream in() {
                return in;
            }

            @Override
            public OutputStream out() {
                return out;
            }

            @Override
            public void close() throws IOException {
                in.close();
                out.close();
            }
        };
    }

    /** A program that asks once to reach its first input. */
    public static final class ReachFirstInput extends StarlProgram {
        private boolean asked;

        public ReachFirstInput(AppContext ctx) {
            super(ctx);
        }

        @Override
        public String name() {
            return "reach-first-input";
        }

        @Override
        public List<Block> blocks() {
            return List.of(Block.of("go", () -> !asked, () -> {
                asked = true;
                ctx.doReachAvoid(ctx.getInput().get(0), ctx.getObstacles());
            }));
        }
    }
}
