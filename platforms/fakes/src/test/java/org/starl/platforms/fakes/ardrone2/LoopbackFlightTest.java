package org.starl.platforms.fakes.ardrone2;

import static org.assertj.core.api.Assertions.assertThat;

import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.util.ArrayList;
import java.util.List;
import java.util.Queue;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.starl.platforms.ardrone2.Airframe;
import org.starl.platforms.ardrone2.ArDrone2;
import org.starl.platforms.ardrone2.control.DroneLimits;
import org.starl.platforms.ardrone2.DroneModel;
import org.starl.platforms.ardrone2.control.FlightState;
import org.starl.platforms.ardrone2.driver.ArDroneDriver;
import org.starl.platforms.ardrone2.driver.Navdata;
import org.starl.platforms.ardrone2.driver.UdpDatagramPort;
import org.starl.runtime.control.ReachAvoidController;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.geom.Workspace;
import org.starl.runtime.plan.PlannerSettings;
import org.starl.runtime.plan.ThreadedPlanning;
import org.starl.runtime.platform.PlatformParameters;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.WallClock;
import org.starl.runtime.trace.TraceSink;
import org.starl.runtime.vars.VariableHolder;

/**
 * The whole stack against the fake drone over real UDP on 127.0.0.1, in wall time: the
 * runtime's controller and the drone's tracker drive the driver; positions come from the
 * fake's model as a motion-capture system would give them.
 */
class LoopbackFlightTest {
    static final Workspace WORLD = new Workspace(ItemPosition.ORIGIN, new ItemPosition(5000, 3000, 3000), 3);
    static final ItemPosition[] SQUARE = {
        new ItemPosition(1000, 1000, 1000), new ItemPosition(1800, 1000, 1000),
        new ItemPosition(1800, 1800, 1000), new ItemPosition(1000, 1800, 1000)};
    /** Take-off, the square and the landing take about 15 s. */
    static final long FLIGHT_TIMEOUT_S = 60;

    @Test
    @Timeout(90)
    void takesOffFliesASquareWithDoReachAvoidAndLandsOverUdp() throws Exception {
        Queue<Throwable> errors = new ConcurrentLinkedQueue<>();
        WallClock robot = new WallClock("robot", errors::add);
        WallClock droneClock = new WallClock("fake-drone", errors::add);
        DroneModel model = new DroneModel(Airframe.AR_DRONE_2_INDOOR_HULL, DroneLimits.INDOOR, Pose.of(1000, 1000, 0, 0));
        FakeArDrone fake = FakeArDrone.onLoopback(droneClock, model, RandomSource.seeded(3));
        InetAddress loopback = InetAddress.getLoopbackAddress();
        ArDroneDriver driver = new ArDroneDriver(robot,
                UdpDatagramPort.to(new InetSocketAddress(loopback, 0), new InetSocketAddress(loopback, fake.atPort())),
                UdpDatagramPort.to(new InetSocketAddress(loopback, 0), new InetSocketAddress(loopback, fake.navdataPort())),
                DroneLimits.INDOOR);
        ArDrone2 platform = new ArDrone2();
        PlatformParameters parameters = platform.defaults();
        ThreadedPlanning planning = new ThreadedPlanning(robot, RandomSource.seeded(9), "planner");
        CountDownLatch landed = new CountDownLatch(1);
        List<String> log = new ArrayList<>();
        AtomicInteger matches = new AtomicInteger();
        AtomicInteger mismatches = new AtomicInteger();
        droneClock.execute(fake::start);
        robot.execute(() -> {
            VariableHolder holder = new VariableHolder(robot, TraceSink.NONE);
            VariableHolder.ProgramPort program = holder.claimProgramPort();
            VariableHolder.PositionPort mocap = holder.claimPositionPort();
            ReachAvoidController controller = new ReachAvoidController(robot, holder, platform, parameters, WORLD,
                    platform.newTracker(parameters, driver), planning, PlannerSettings.forPlatform(platform), TraceSink.NONE,
                    2 * parameters.radiusMm() + parameters.qdMm());
            driver.start();
            robot.schedulePeriodic(0, parameters.sensorPeriodMicros(),
                    () -> mocap.record(fake.truePose().position(), fake.truePose().yawRad()));
            controller.start();
            int[] leg = {-1};
            long startMicros = robot.nowMicros();
            robot.schedulePeriodic(parameters.programPeriodMicros(), parameters.programPeriodMicros(), () -> {
                compareNavdata(driver, fake, matches, mismatches);
                double t = (robot.nowMicros() - startMicros) / 1e6;
                if (leg[0] < 0 || (leg[0] < SQUARE.length && holder.flags().done())) {
                    if (leg[0] >= 0) {
                        log.add(String.format(java.util.Locale.ROOT, "reached %s at %.1f s", SQUARE[leg[0]], t));
                    }
                    leg[0]++;
                    if (leg[0] < SQUARE.length) {
                        program.doReachAvoid(SQUARE[leg[0]], Obstacles.NONE);
                    } else {
                        controller.halt();
                        driver.land();
                    }
                } else if (leg[0] == SQUARE.length && driver.flightState() == FlightState.LANDED
                        && fake.trueState() == FlightState.LANDED) {
                    log.add(String.format(java.util.Locale.ROOT, "landed at %.1f s", t));
                    leg[0]++;
                    landed.countDown();
                }
            });
        });
        boolean finished = landed.await(FLIGHT_TIMEOUT_S, TimeUnit.SECONDS);
        CountDownLatch closed = new CountDownLatch(2);
        robot.execute(() -> {
            planning.close();
            driver.close();
            closed.countDown();
        });
        droneClock.execute(() -> {
            fake.close();
            closed.countDown();
        });
        assertThat(closed.await(5, TimeUnit.SECONDS)).isTrue();
        robot.close();
        droneClock.close();

        assertThat(errors).as("no task threw").isEmpty();
        assertThat(finished).as("took off, flew the square and landed within %d s: %s", FLIGHT_TIMEOUT_S, log).isTrue();
        assertThat(log).hasSize(SQUARE.length + 1);
        assertThat(fake.demoMode()).isTrue();
        assertThat(fake.flatTrims()).isEqualTo(1);
        assertThat(fake.watchdogHovers()).as("the driver never let the watchdog fire").isZero();
        assertThat(driver.longestGapMicros()).isLessThan(ArDroneDriver.WATCHDOG_MICROS);
        assertThat(matches.get()).as("navdata decoded equals navdata sent").isGreaterThan(50);
        assertThat(mismatches.get()).isZero();
        assertThat(model.altitudeMm()).isZero();
        assertThat(model.pose().position().planarDistance(SQUARE[3])).isLessThan(400);
    }

    /** The driver's newest navdata must be exactly the packet the fake sent with that sequence number. */
    private static void compareNavdata(ArDroneDriver driver, FakeArDrone fake, AtomicInteger matches,
                                       AtomicInteger mismatches) {
        Navdata decoded = driver.latestNavdata();
        if (decoded == null) {
            return;
        }
        Navdata sent = fake.sentNavdata(decoded.sequence());
        if (sent == null) {
            return;
        }
        (sent.equals(decoded) ? matches : mismatches).incrementAndGet();
    }
}
