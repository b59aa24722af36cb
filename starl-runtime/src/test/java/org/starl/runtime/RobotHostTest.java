package org.starl.runtime;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.ArrayList;
import java.util.List;
import java.util.function.Consumer;
import org.junit.jupiter.api.Test;
import org.starl.runtime.avoid.NeighbourSource;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.net.GroupKey;
import org.starl.runtime.net.Transport;
import org.starl.runtime.net.TransportStats;
import org.starl.runtime.plan.DeferredPlanning;
import org.starl.runtime.platform.Actuators;
import org.starl.runtime.platform.Disturbance;
import org.starl.runtime.platform.PlantModel;
import org.starl.runtime.platform.RobotLink;
import org.starl.runtime.position.PositionSource;
import org.starl.runtime.position.PushedPositions;
import org.starl.runtime.program.AppContext;
import org.starl.runtime.program.Block;
import org.starl.runtime.program.StarlProgram;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.testplants.Unicycle;
import org.starl.runtime.time.ManualClock;

/**
 * A robot wired by {@link RobotHost} on a manual clock: a unicycle plant behind a link, fixes
 * from a source the test scripts. Nothing moves before the first fix; a lost position holds
 * the robot once, through the controller, and the call goes on when it is known again.
 */
class RobotHostTest {
    private static final ItemPosition TARGET = ItemPosition.of(3000, 1000);

    private final ManualClock clock = new ManualClock();
    private final Unicycle platform = new Unicycle();
    private final PlantModel plant = platform.newPlant(platform.defaults(), Pose.of(1000, 1000, 0, 0));
    private final CountingLink link = new CountingLink((Unicycle.Drive) plant.actuators());
    private final Scripted positions = new Scripted();
    private final List<String> log = new ArrayList<>();

    private RobotHost.Builder robot() {
        return RobotHost.builder(0, 1, platform, clock)
                .positions(positions)
                .transport(new Silent())
                .group(1, GroupKey.fromPassphrase("host test"))
                .program(ReachOnce::new)
                .world(ItemPosition.ORIGIN, new ItemPosition(5000, 3000, 3000), Obstacles.NONE)
                .inputs(List.of(TARGET))
                .planning((c, random) -> new DeferredPlanning(c, random, 5_000, 10))
                .log(log::add);
    }

    @Test
    void nothingMovesBeforeTheFirstFixAndALostPositionHoldsTheRobotOnce() {
        RobotHost host = robot().link(link).build();
        RandomSource noise = RandomSource.seeded(3);
        clock.schedulePeriodic(0, 10_000, () -> plant.step(0.01, Disturbance.NONE, noise));
        clock.schedulePeriodic(0, 50_000, () -> positions.robot.fixed(plant.pose().position(), plant.pose().yawRad()));
        host.start();
        clock.advanceBy(1_000_000);
        assertThat(host.started()).isFalse();
        assertThat(link.released).isFalse();
        assertThat(host.runtime().holder().reachAvoidCalls()).as("calls before the first fix").isZero();

        clock.execute(positions.robot::known);
        clock.advanceBy(2_000_000);
        assertThat(link.released).isTrue();
        assertThat(log).containsExactly("first position fix: the program starts");
        assertThat(host.runtime().holder().flags().active()).isTrue();
        assertThat(plant.pose().position().planarDistance(ItemPosition.of(1000, 1000))).isGreaterThan(100);

        int stopsBefore = link.stops;
        int commandsBefore = link.commands;
        clock.execute(() -> positions.robot.lost("no position fix for 500 ms"));
        clock.advanceBy(1);
        assertThat(link.stops - stopsBefore).as("stops for one lost position").isEqualTo(1);
        assertThat(host.runtime().holder().flags().active()).isFalse();
        ItemPosition heldAt = plant.pose().position();
        clock.advanceBy(2_000_000);
        assertThat(plant.pose().position().planarDistance(heldAt)).as("drift while held, mm").isLessThan(1);
        assertThat(link.commands - commandsBefore).as("commands while held: the one stop").isEqualTo(1);

        clock.execute(positions.robot::known);
        clock.advanceBy(20_000_000);
        assertThat(host.runtime().holder().flags().done()).isTrue();
        assertThat(log).containsExactly("first position fix: the program starts",
                "no position fix for 500 ms: holding the robot", "position fixes are back: moving again");
        assertThat(link.parked).isFalse();
    }

    @Test
    void aPushedSourceStartsTheProgramAtOnce() {
        PushedPositions pushed = new PushedPositions(NeighbourSource.NONE);
        RobotHost host = robot().actuators(plant.actuators()).positions(pushed).build();
        pushed.push(plant.pose().position(), plant.pose().yawRad());
        host.start();
        clock.advanceBy(500_000);
        assertThat(host.started()).isTrue();
        assertThat(host.runtime().holder().reachAvoidCalls()).isEqualTo(1);
    }

    @Test
    void aLinkFailureIsToldOnce() {
        List<String> failures = new ArrayList<>();
        RobotHost host = robot().link(link).onFailure(failures::add).build();
        host.start();
        link.failure = "the serial link to the robot failed: gone";
        clock.advanceBy(2_000_000);
        assertThat(failures).containsExactly("the serial link to the robot failed: gone");
    }

    @Test
    void aRobotWithoutItsPartsIsRefusedNamingThePart() {
        assertThatThrownBy(() -> robot().build()).isInstanceOf(IllegalStateException.class)
                .hasMessageContaining("either a link or actuators");
        assertThatThrownBy(() -> robot().link(link).actuators(plant.actuators()).build())
                .hasMessageContaining("either a link or actuators");
        assertThatThrownBy(() -> robot().link(link).positions(null).build())
                .hasMessage("the robot's positions is not set");
    }

    /** A source whose every word the test says. */
    private final class Scripted implements PositionSource {
        PositionSource.Robot robot;

        @Override
        public NeighbourSource neighbours() {
            return NeighbourSource.NONE;
        }

        @Override
        public void connect(PositionSource.Robot robot) {
            this.robot = robot;
        }

        @Override
        public void start() {
            // As a feed: the position is known at the first fix, which the test tells.
        }

        @Override
        public void stop() {
        }
    }

    /** The plant's drive behind a switch, as a real link has it, counting stops. */
    private static final class CountingLink implements RobotLink {
        final Unicycle.Drive drive;
        boolean released;
        boolean parked;
        /** Every command the tracker sent, and those that stop the robot. */
        int commands;
        int stops;
        String failure;

        CountingLink(Unicycle.Drive drive) {
            this.drive = drive;
        }

        @Override
        public Actuators actuators() {
            return new Unicycle.Drive() {
                @Override
                public void drive(double speedMmPerS, double turnRadPerS) {
                    commands++;
                    if (speedMmPerS == 0 && turnRadPerS == 0) {
                        stops++;
                    }
                    if (released) {
                        drive.drive(speedMmPerS, turnRadPerS);
                    }
                }

                @Override
                public void stop() {
                    commands++;
                    stops++;
                    drive.stop();
                }
            };
        }

        @Override
        public void release() {
            released = true;
        }

        @Override
        public String failure() {
            return failure;
        }

        @Override
        public void park() {
            parked = true;
        }

        @Override
        public boolean parked() {
            return parked;
        }

        @Override
        public void close() {
        }
    }

    /** A transport to nobody: a robot of one. */
    private static final class Silent implements Transport {
        @Override
        public int selfId() {
            return 0;
        }

        @Override
        public void send(int peerId, byte[] datagram) {
        }

        @Override
        public void broadcast(byte[] datagram) {
        }

        @Override
        public void setReceiver(Consumer<byte[]> receiver) {
        }

        @Override
        public TransportStats stats() {
            return new TransportStats(0, 0, 0);
        }

        @Override
        public void close() {
        }
    }

    /** Asks once to reach its first input. */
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
