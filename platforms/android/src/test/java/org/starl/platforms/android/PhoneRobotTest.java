package org.starl.platforms.android;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.io.PipedInputStream;
import java.io.PipedOutputStream;
import java.net.DatagramPacket;
import java.net.DatagramSocket;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.starl.platforms.fakes.create.FakeCreate;
import org.starl.platforms.irobotcreate.CreateModel;
import org.starl.platforms.irobotcreate.driver.OiMode;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.position.PositionFix;
import org.starl.runtime.program.AppContext;
import org.starl.runtime.program.Block;
import org.starl.runtime.program.ProgramFactory;
import org.starl.runtime.program.StarlProgram;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.WallClock;
import org.starl.runtime.trace.TraceSink;

/**
 * The phone's wiring without the phone: the Bluetooth link replaced by piped streams to a
 * fake Create, fixes from the fake's own model over UDP. The robot reaches a way-point and is
 * left stopped and passive.
 */
class PhoneRobotTest {

    @Test
    @Timeout(value = 60, unit = TimeUnit.SECONDS)
    void reachesAWaypointAndIsLeftPassive() throws Exception {
        List<Throwable> errors = Collections.synchronizedList(new ArrayList<>());
        List<String> log = Collections.synchronizedList(new ArrayList<>());
        int[] ports = freePorts(2);
        PhoneConfig config = PhoneConfig.parse(PhoneConfigTest.properties(PhoneConfigTest.GOOD
                .replace("id=1", "id=0")
                .replace("participants=127.0.0.1:7001, 127.0.0.1:7002", "participants=127.0.0.1:" + ports[0])
                .replace("positions.port=9002", "positions.port=" + ports[1])
                .replace("1000,1000;2000,1500", "1200,800")));
        PipedInputStream fromCreate = new PipedInputStream(1 << 16);
        PipedOutputStream createOut = new PipedOutputStream(fromCreate);
        PipedInputStream toCreateIn = new PipedInputStream(1 << 16);
        PipedOutputStream toCreate = new PipedOutputStream(toCreateIn);
        WallClock fakeClock = new WallClock("fake-create", errors::add);
        WallClock server = new WallClock("position-server", errors::add);
        FakeCreate fake = new FakeCreate(fakeClock, new CreateModel(CreateModel.Settings.CREATE_1,
                Pose.of(500, 500, 0, 0)), RandomSource.seeded(1), toCreateIn, createOut);
        fake.startReader("fake-reader");
        fake.start();
        ProgramFactory program = ReachOnce::new;
        PhoneRobot robot = new PhoneRobot(config, program, fromCreate, toCreate, TraceSink.NONE, log::add);
        try (DatagramSocket socket = new DatagramSocket()) {
            server.schedulePeriodic(0, 50_000, () -> {
                Pose pose = fake.truePose();
                byte[] line = new PositionFix("create1", pose.position(), pose.yawRad()).format()
                        .getBytes(StandardCharsets.UTF_8);
                try {
                    socket.send(new DatagramPacket(line, line.length,
                            new InetSocketAddress(InetAddress.getLoopbackAddress(), ports[1])));
                } catch (IOException e) {
                    errors.add(e);
                }
            });
            long deadline = System.currentTimeMillis() + 40_000;
            while (fake.truePose().position().planarDistance(config.inputs().get(0)) > 150) {
                assertThat(System.currentTimeMillis()).as("the robot reaches the way-point").isLessThan(deadline);
                Thread.sleep(100);
            }
        } finally {
            server.close();
            robot.close();
        }
        Thread.sleep(300);
        assertThat(fake.mode()).isEqualTo(OiMode.PASSIVE);
        assertThat(log).contains("first position fix: the program starts");
        assertThat(errors).isEmpty();
        fake.close();
        fakeClock.close();
    }

    static int[] freePorts(int count) throws IOException {
        int[] ports = new int[count];
        List<DatagramSocket> sockets = new ArrayList<>();
        for (int i = 0; i < count; i++) {
            DatagramSocket socket = new DatagramSocket(0, InetAddress.getLoopbackAddress());
            sockets.add(socket);
            ports[i] = socket.getLocalPort();
        }
        for (DatagramSocket socket : sockets) {
            socket.close();
        }
        return ports;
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
