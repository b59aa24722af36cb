package org.starl.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.FileInputStream;
import java.io.FileOutputStream;
import java.net.DatagramSocket;
import java.net.InetAddress;
import java.net.InetSocketAddress;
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
import org.starl.platforms.fakes.create.FakeCreate;
import org.starl.platforms.fakes.create.PtyPair;
import org.starl.platforms.irobotcreate.CreateModel;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.WallClock;
import org.starl.sim.check.TraceAssertions;

/**
 * The end-to-end race with each robot in a network namespace of its own: one robot's link is
 * cut once the race is under way, the others move the shared index on without it, then the
 * link is restored. The cut robot loses its position fixes too, so it holds; afterwards the
 * shared index converges on every robot (it hears the update it missed) and the race completes. Skipped, saying why, where namespaces cannot be made (not root, no ip).
 */
class NetnsRunTest {
    private static final String WAYPOINTS = "[[1500, 1000], [2500, 1500], [1500, 2000], [1000, 1200]]";
    private static final int WAYPOINT_COUNT = 4;
    private static final int CUT = 2;
    private static final Duration MIN_CUT = Duration.ofSeconds(1);
    private static final int PEER_PORT = 7101;
    private static final int FEED_PORT = 9101;

    @TempDir
    Path dir;

    @Test
    @Timeout(value = 120, unit = TimeUnit.SECONDS)
    void aCutLinkIsRestoredAndTheRaceCompletes() throws Exception {
        assumeTrue(PtyPair.socatInstalled(), "socat is not installed, so the namespace run is skipped");
        String why = Netns.unavailable();
        assumeTrue(why == null, "network namespaces cannot be made here, so the namespace run is skipped (" + why
                + "); it needs root and iproute2");
        Path jar = RunEndToEndTest.compileRace(dir);
        int n = RunEndToEndTest.STARTS.length;
        List<Throwable> errors = Collections.synchronizedList(new ArrayList<>());
        List<PtyPair> ptys = new ArrayList<>();
        List<FakeCreate> fakes = new ArrayList<>();
        List<Process> robots = new ArrayList<>();
        WallClock fakeClock = new WallClock("fake-creates", errors::add);
        WallClock serverClock = new WallClock("position-server", errors::add);
        try (Netns net = Netns.create(n);
             DatagramSocket server = new DatagramSocket(new InetSocketAddress(InetAddress.getByName(Netns.HOST), 0))) {
            List<String> participants = new ArrayList<>();
            for (int i = 0; i < n; i++) {
                participants.add(Netns.address(i) + ":" + PEER_PORT);
            }
            List<Path> traces = new ArrayList<>();
            for (int i = 0; i < n; i++) {
                PtyPair pty = PtyPair.open();
                ptys.add(pty);
                double[] start = RunEndToEndTest.STARTS[i];
                FakeCreate fake = new FakeCreate(fakeClock, new CreateModel(CreateModel.Settings.CREATE_1,
                        Pose.of(start[0], start[1], 0, start[2])), RandomSource.seeded(i),
                        new FileInputStream(pty.fakeEnd), new FileOutputStream(pty.fakeEnd));
                fake.startReader("fake-create-reader-" + i);
                fake.start();
                fakes.add(fake);
                Path trace = dir.resolve("robot" + i + ".jsonl");
                traces.add(trace);
                Path config = dir.resolve("robot" + i + ".json");
                Files.writeString(config, RunEndToEndTest.config(i, participants, FEED_PORT, pty.robotEnd, trace,
                        WAYPOINTS));
                robots.add(RunEndToEndTest.startRobot(net.exec(i), jar, config, dir.resolve("robot" + i + ".log")));
            }
            serverClock.schedulePeriodic(0, 50_000, () -> {
                for (int i = 0; i < n; i++) {
                    RunEndToEndTest.send(server, fakes.get(i).truePose(), "create" + i,
                            new InetSocketAddress(Netns.address(i), FEED_PORT));
                }
            });
            // Under way: someone has reached the first way-point.
            RunEndToEndTest.awaitSharedIndex(traces, robots, 1, 1);
            net.cut(CUT);
            // The others go on without the cut robot: they move the shared index on, which it cannot hear.
            RunEndToEndTest.awaitSharedIndex(traces.subList(0, CUT), robots.subList(0, CUT), 2, CUT);
            // The cut lasts at least MIN_CUT, and all along the cut robot has not heard of way-point 2.
            await("the cut robot deaf to way-point 2").during(MIN_CUT).atMost(MIN_CUT.plusSeconds(5))
                    .until(() -> !RunEndToEndTest.sharedIndex(2).matcher(Files.readString(traces.get(CUT))).find());
            assertThat(RunEndToEndTest.sharedIndex(2).matcher(Files.readString(traces.get(CUT))).find())
                    .as("the cut robot has not heard of way-point 2 while cut").isFalse();
            net.restore(CUT);
            RunEndToEndTest.awaitSharedIndex(traces, robots, WAYPOINT_COUNT, n);
            for (Process robot : robots) {
                robot.destroy();
            }
            for (int i = 0; i < n; i++) {
                assertThat(robots.get(i).waitFor(20, TimeUnit.SECONDS)).as("robot %d stops on SIGTERM", i).isTrue();
            }
            String cutLog = Files.readString(dir.resolve("robot" + CUT + ".log"));
            assertThat(cutLog).as("the cut robot held without fixes and moved on after")
                    .contains("holding the robot").contains("position fixes are back");
            for (int i = 0; i < n; i++) {
                TraceAssertions.assertSemantics(traces.get(i));
            }
            assertThat(errors).isEmpty();
            RunEndToEndTest.keep(dir, "run-netns");
        } finally {
            for (Process robot : robots) {
                robot.destroyForcibly();
                robot.waitFor(5, TimeUnit.SECONDS);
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
}
