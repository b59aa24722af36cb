package org.starl.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.net.DatagramSocket;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.starl.platforms.ardrone2.Airframe;
import org.starl.platforms.ardrone2.control.DroneLimits;
import org.starl.platforms.ardrone2.DroneModel;
import org.starl.platforms.ardrone2.control.FlightState;
import org.starl.platforms.fakes.ardrone2.FakeArDrone;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.testsupport.ReservedPorts;
import org.starl.runtime.time.WallClock;
import org.starl.sim.check.TraceAssertions;

/**
 * Three {@code starl run} processes on 127.0.0.1, each flying a fake AR.Drone 2.0 over
 * loopback UDP (AT commands and navdata), with positions from the fakes' own models: they
 * fly the waypoint race at 1 m to completion, land on SIGTERM, and their traces pass the checker.
 */
class DroneRunTest {
    private static final double[][] STARTS = {{500, 500}, {3500, 2500}, {500, 2500}};
    private static final String WAYPOINTS = "[[1500, 1000, 1000], [2500, 1500, 1000], [1500, 2000, 1000]]";

    @TempDir
    Path dir;

    @Test
    @Timeout(value = 90, unit = TimeUnit.SECONDS)
    void threeDronesFlyTheRaceAndLand() throws Exception {
        Path jar = RunEndToEndTest.compileRace(dir);
        int n = STARTS.length;
        List<Throwable> errors = Collections.synchronizedList(new ArrayList<>());
        List<FakeArDrone> fakes = new ArrayList<>();
        List<Process> robots = new ArrayList<>();
        WallClock fakeClock = new WallClock("fake-drones", errors::add);
        WallClock serverClock = new WallClock("position-server", errors::add);
        try (DatagramSocket server = new DatagramSocket()) {
            int[] ports = ReservedPorts.reserve(2 * n);
            List<String> participants = new ArrayList<>();
            for (int p = 0; p < n; p++) {
                participants.add("127.0.0.1:" + ports[p]);
            }
            List<Path> traces = new ArrayList<>();
            for (int i = 0; i < n; i++) {
                FakeArDrone fake = FakeArDrone.onLoopback(fakeClock, new DroneModel(Airframe.AR_DRONE_2_INDOOR_HULL,
                        DroneLimits.INDOOR, Pose.of(STARTS[i][0], STARTS[i][1], 0, 0)), RandomSource.seeded(i));
                fake.start();
                fakes.add(fake);
                Path trace = dir.resolve("robot" + i + ".jsonl");
                traces.add(trace);
                String platform = "{\"name\": \"ardrone2\", \"address\": \"127.0.0.1\", \"atPort\": " + fake.atPort()
                        + ", \"navdataPort\": " + fake.navdataPort() + "}";
                Path config = dir.resolve("robot" + i + ".json");
                Files.writeString(config, RunEndToEndTest.config(i, participants, ports[n + i], platform, trace,
                        WAYPOINTS, "drone" + i));
                robots.add(RunEndToEndTest.startRobot(jar, config, dir.resolve("robot" + i + ".log")));
            }
            serverClock.schedulePeriodic(0, 50_000, () -> {
                for (int i = 0; i < n; i++) {
                    RunEndToEndTest.send(server, fakes.get(i).truePose(), "drone" + i, ports[n + i]);
                }
            });
            RunEndToEndTest.awaitRaceEnd(traces, robots);
            for (Process robot : robots) {
                robot.destroy();
            }
            for (int i = 0; i < n; i++) {
                assertThat(robots.get(i).waitFor(20, TimeUnit.SECONDS)).as("robot %d stops on SIGTERM", i).isTrue();
            }
            for (int i = 0; i < n; i++) {
                String log = Files.readString(dir.resolve("robot" + i + ".log"));
                assertThat(log).as("robot %d's log", i).contains("first position fix").contains("stopped")
                        .doesNotContain("did not report itself parked");
                assertThat(fakes.get(i).trueState()).as("drone %d landed", i).isEqualTo(FlightState.LANDED);
                TraceAssertions.assertSemantics(traces.get(i));
            }
            assertThat(errors).isEmpty();
            RunEndToEndTest.keep(dir, "run-drones");
        } finally {
            for (Process robot : robots) {
                robot.destroyForcibly();
            }
            serverClock.close();
            for (FakeArDrone fake : fakes) {
                fake.close();
            }
            fakeClock.close();
        }
    }
}
