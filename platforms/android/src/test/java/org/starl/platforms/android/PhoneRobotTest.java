package org.starl.platforms.android;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;

import java.io.ByteArrayOutputStream;
import java.io.FilterOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.io.PipedInputStream;
import java.io.PipedOutputStream;
import java.net.DatagramPacket;
import java.net.DatagramSocket;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.function.Supplier;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.starl.platforms.fakes.create.FakeCreate;
import org.starl.platforms.irobotcreate.CreateModel;
import org.starl.platforms.irobotcreate.driver.OiMode;
import org.starl.platforms.irobotcreate.driver.OpenInterface;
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
import org.starl.runtime.trace.TraceSink;

/**
 * The phone's wiring without the phone: the Bluetooth link replaced by piped streams to a
 * fake Create, fixes from the fake's own model over UDP. The robot reaches a way-point and is
 * left stopped and passive; when the feed falls silent it is held, once, and moves on when
 * fixes come back.
 */
class PhoneRobotTest {
    private final List<Throwable> errors = Collections.synchronizedList(new ArrayList<>());
    private final List<String> log = Collections.synchronizedList(new ArrayList<>());
    private final AtomicBoolean feeding = new AtomicBoolean(true);
    /** Every byte the phone sent the Create. */
    private final ByteArrayOutputStream sent = new ByteArrayOutputStream();
    private WallClock fakeClock;
    private WallClock server;
    private FakeCreate fake;
    private DatagramSocket socket;

    @AfterEach
    void stopTheFakes() {
        if (server != null) {
            server.close();
        }
        if (socket != null) {
            socket.close();
        }
        if (fake != null) {
            fake.close();
        }
        if (fakeClock != null) {
            fakeClock.close();
        }
    }

    @Test
    @Timeout(value = 60, unit = TimeUnit.SECONDS)
    void reachesAWaypointAndIsLeftPassive() throws Exception {
        int[] ports = ReservedPorts.reserve(2);
        PhoneConfig config = config(ports, "1200, 800");
        PhoneRobot robot = startRobot(config, ports[1]);
        try {
            await("the robot reaches the way-point").atMost(Duration.ofSeconds(40))
                    .until(() -> distanceTo(config.inputs().get(0)) <= 150);
        } finally {
            server.close();
            robot.close();
        }
        await("the Create is left passive").atMost(Duration.ofSeconds(5)).until(() -> fake.mode() == OiMode.PASSIVE);
        assertThat(log).contains("first position fix: the program starts");
        assertThat(errors).isEmpty();
    }

    @Test
    @Timeout(value = 60, unit = TimeUnit.SECONDS)
    void aSilentFeedHoldsTheRobotOnceUntilFixesReturn() throws Exception {
        int[] ports = ReservedPorts.reserve(2);
        PhoneConfig config = config(ports, "2000, 2000");
        PhoneRobot robot = startRobot(config, ports[1]);
        try {
            ItemPosition start = fake.truePose().position();
            await("the robot is under way").atMost(Duration.ofSeconds(20))
                    .until(() -> fake.truePose().position().planarDistance(start) > 300);
            int stopsBefore = stopsSent();
            feeding.set(false);
            await("the robot holds").atMost(Duration.ofSeconds(5))
                    .until(() -> log.contains("no position fix for 500 ms: holding the robot"));
            assertThat(onClock(robot, () -> robot.runtime().holder().flags().active())).as("active while held")
                    .isFalse();
            // Where it stopped: the stop is on the wire when the log says so, but the fake may not have read it yet.
            Pose[] last = {fake.truePose()};
            await("the held robot comes to rest").pollInterval(Duration.ofMillis(50)).atMost(Duration.ofSeconds(5))
                    .until(() -> {
                        Pose now = fake.truePose();
                        boolean still = now.position().planarDistance(last[0].position()) < 0.5;
                        last[0] = now;
                        return still;
                    });
            Pose held = last[0];
            await("the held robot stays where it stopped").during(Duration.ofSeconds(1))
                    .atMost(Duration.ofSeconds(2))
                    .until(() -> fake.truePose().position().planarDistance(held.position()) < 20);
            assertThat(stopsSent() - stopsBefore).as("stop commands sent for one silent feed").isEqualTo(1);

            feeding.set(true);
            await("the robot moves on").atMost(Duration.ofSeconds(5))
                    .until(() -> log.contains("position fixes are back: moving again"));
            await("the robot reaches the way-point").atMost(Duration.ofSeconds(40))
                    .until(() -> distanceTo(config.inputs().get(0)) <= 150);
        } finally {
            server.close();
            robot.close();
        }
        await("the Create is left passive").atMost(Duration.ofSeconds(5)).until(() -> fake.mode() == OiMode.PASSIVE);
        assertThat(errors).isEmpty();
    }

    /** The phone's config with this robot as participant 0 alone, its feed on {@code ports[1]}, one way-point. */
    private static PhoneConfig config(int[] ports, String waypoint) throws Exception {
        return PhoneConfig.parse(PhoneConfigTest.NAME, PhoneConfigTest.GOOD
                .replace("\"id\": 1", "\"id\": 0")
                .replace("[\"127.0.0.1:7001\", \"127.0.0.1:7002\"]", "[\"127.0.0.1:" + ports[0] + "\"]")
                .replace("\"port\": 9002", "\"port\": " + ports[1])
                .replace("[[1000, 1000], [2000, 1500]]", "[[" + waypoint + "]]"), Path.of("."), null);
    }

    /** A fake Create at (500, 500) on pipes, a position server sending its true pose every 50 ms, and the robot. */
    private PhoneRobot startRobot(PhoneConfig config, int feedPort) throws IOException {
        PipedInputStream fromCreate = new PipedInputStream(1 << 16);
        PipedOutputStream createOut = new PipedOutputStream(fromCreate);
        PipedInputStream toCreateIn = new PipedInputStream(1 << 16);
        OutputStream toCreate = new Recording(new PipedOutputStream(toCreateIn));
        fakeClock = new WallClock("fake-create", errors::add);
        server = new WallClock("position-server", errors::add);
        fake = new FakeCreate(fakeClock, new CreateModel(CreateModel.Settings.CREATE_1, Pose.of(500, 500, 0, 0)),
                RandomSource.seeded(1), toCreateIn, createOut);
        fake.startReader("fake-reader");
        fake.start();
        ProgramFactory program = ReachOnce::new;
        PhoneRobot robot = new PhoneRobot(config, program, fromCreate, toCreate, TraceSink.NONE, log::add);
        socket = new DatagramSocket();
        server.schedulePeriodic(0, 50_000, () -> {
            if (!feeding.get()) {
                return;
            }
            Pose pose = fake.truePose();
            byte[] line = new PositionFix("create1", pose.position(), pose.yawRad()).format()
                    .getBytes(StandardCharsets.UTF_8);
            try {
                socket.send(new DatagramPacket(line, line.length,
                        new InetSocketAddress(InetAddress.getLoopbackAddress(), feedPort)));
            } catch (IOException e) {
                errors.add(e);
            }
        });
        return robot;
    }

    /** {@code read} of the robot's stack, on its clock, the one thread that may touch it. */
    private static <T> T onClock(PhoneRobot robot, Supplier<T> read) throws Exception {
        return CompletableFuture.supplyAsync(read, robot.clock()::execute).get(5, TimeUnit.SECONDS);
    }

    private double distanceTo(ItemPosition target) {
        return fake.truePose().position().planarDistance(target);
    }

    /** How many times the phone told the Create to stop (drive straight at 0). */
    private int stopsSent() {
        byte[] bytes;
        synchronized (sent) {
            bytes = sent.toByteArray();
        }
        byte[] stop = OpenInterface.driveStraight(0);
        int count = 0;
        for (int i = 0; i + stop.length <= bytes.length; i++) {
            boolean match = true;
            for (int j = 0; j < stop.length && match; j++) {
                match = bytes[i + j] == stop[j];
            }
            if (match) {
                count++;
                i += stop.length - 1;
            }
        }
        return count;
    }

    /** The stream to the Create, keeping a copy of every byte in {@link #sent}. */
    private final class Recording extends FilterOutputStream {
        Recording(OutputStream out) {
            super(out);
        }

        @Override
        public void write(int b) throws IOException {
            synchronized (sent) {
                sent.write(b);
            }
            out.write(b);
        }

        @Override
        public void write(byte[] b, int off, int len) throws IOException {
            synchronized (sent) {
                sent.write(b, off, len);
            }
            out.write(b, off, len);
        }
    }

    /** A program that asks once to reach its first input. */
    public static final class ReachOnce extends StarlProgram {
        private boolean asked;

        public ReachOnce(AppContext ctx) {
            super(ctx);
        }

        @Override
        public String name() {
            return "reach-once";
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
