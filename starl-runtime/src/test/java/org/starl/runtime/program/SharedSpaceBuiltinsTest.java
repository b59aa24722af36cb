package org.starl.runtime.program;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.starl.runtime.dsm.DsmConfig;
import org.starl.runtime.dsm.SharedMemory;
import org.starl.runtime.error.StarlRuntimeError;
import org.starl.runtime.geom.BoxObstacle;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.RoundObstacle;
import org.starl.runtime.net.MessageChannel;
import org.starl.runtime.net.MessageKind;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.ManualClock;
import org.starl.runtime.trace.TraceSink;
import org.starl.runtime.vars.VariableHolder;

/** The built-ins that keep robots apart: ball, column, union, within, planarDist, platform, blocked. */
class SharedSpaceBuiltinsTest {
    private static final ItemPosition LEADER = new ItemPosition(1000, 1000, 0);
    private final ManualClock clock = new ManualClock();

    private AppContext context(String platform, int dims, VariableHolder holder) {
        MessageChannel silent = new MessageChannel() {
            @Override
            public int selfId() {
                return 0;
            }

            @Override
            public void broadcast(MessageKind kind, byte[] payload) {
            }

            @Override
            public void send(int peerId, MessageKind kind, byte[] payload) {
            }

            @Override
            public void subscribe(MessageKind kind, MessageHandler handler) {
            }
        };
        SharedMemory shared = new SharedMemory(silent, 2, clock, RandomSource.seeded(1), TraceSink.NONE,
                DsmConfig.DEFAULT);
        return new AppContext(0, 2, platform, dims, clock, holder, shared, List.of(), Obstacles.NONE,
                RandomSource.seeded(2), TraceSink.NONE, null);
    }

    private AppContext context(String platform, int dims) {
        return context(platform, dims, new VariableHolder(clock, TraceSink.NONE));
    }

    @Test
    void ballAndColumnAreOneRoundObstacleEach() {
        assertThat(Builtins.ball(LEADER, 600).items()).containsExactly(RoundObstacle.ball(LEADER, 600));
        assertThat(Builtins.column(LEADER, 600).items()).containsExactly(RoundObstacle.column(LEADER, 600));
    }

    @Test
    void aBadRadiusOrCentreIsARunTimeErrorThatSaysWhatIsWrong() {
        assertThatThrownBy(() -> Builtins.ball(LEADER, -1)).isInstanceOf(StarlRuntimeError.class)
                .hasMessage("ball(p, r): the radius r must be a finite number >= 0, not -1.0");
        assertThatThrownBy(() -> Builtins.column(LEADER, Double.NaN)).isInstanceOf(StarlRuntimeError.class)
                .hasMessage("column(p, r): the radius r must be a finite number >= 0, not NaN");
        assertThatThrownBy(() -> Builtins.ball(LEADER, Double.POSITIVE_INFINITY)).isInstanceOf(StarlRuntimeError.class)
                .hasMessageContaining("not Infinity");
        assertThatThrownBy(() -> Builtins.ball(new ItemPosition(0, Double.NaN, 0), 1))
                .isInstanceOf(StarlRuntimeError.class)
                .hasMessage("ball(p, r): the centre p must be a finite position, not (0.0, NaN, 0.0)");
    }

    @Test
    void unionKeepsEveryObstacleOfBothAndTakesTheEmptySet() {
        Obstacles wall = new Obstacles(List.of(new BoxObstacle(new ItemPosition(2000, 0, 0),
                new ItemPosition(2100, 3000, 3000))));
        Obstacles both = Builtins.union(wall, Builtins.ball(LEADER, 600));
        assertThat(both.items()).hasSize(2);
        assertThat(Builtins.union(Obstacles.NONE, wall)).isEqualTo(wall);
        assertThat(Builtins.union(Obstacles.NONE, Obstacles.NONE).isEmpty()).isTrue();
    }

    @Test
    void planarDistIgnoresHeightAndDistDoesNot() {
        ItemPosition high = new ItemPosition(1300, 1400, 1200);
        assertThat(Builtins.planarDist(LEADER, high)).isCloseTo(500, within(1e-9));
        assertThat(Builtins.dist(LEADER, high)).isCloseTo(1300, within(1e-9));
    }

    @Test
    void withinMeasuresAsTheRobotsPlatformDoes() {
        Obstacles ball = Builtins.ball(LEADER, 600);
        ItemPosition above = new ItemPosition(1000, 1000, 1000);
        AppContext create = context("irobot-create", 2);
        AppContext drone = context("ardrone2", 3);
        assertThat(create.within(above, ball, 0)).as("a ground robot measures in the plane").isTrue();
        assertThat(drone.within(above, ball, 399)).as("an aircraft measures in space").isFalse();
        assertThat(drone.within(above, ball, 400)).isTrue();
        assertThat(drone.within(above, Builtins.column(LEADER, 600), 0)).as("a column is planar for all").isTrue();
        assertThat(create.within(LEADER, Obstacles.NONE, 1e12)).as("nothing is near the empty set").isFalse();
        assertThat(create.within(ItemPosition.of(2000, 1000), ball, 400)).isTrue();
        assertThat(create.within(ItemPosition.of(2000, 1000), ball, 399.9)).isFalse();
        assertThatThrownBy(() -> create.within(LEADER, ball, Double.POSITIVE_INFINITY))
                .isInstanceOf(StarlRuntimeError.class)
                .hasMessage("within(p, U, d): the distance d must be a finite number, not Infinity");
        assertThatThrownBy(() -> create.within(LEADER, ball, Double.NaN)).isInstanceOf(StarlRuntimeError.class);
    }

    @Test
    void platformIsTheNameScenariosUse() {
        assertThat(context("ardrone2", 3).platform()).isEqualTo("ardrone2");
        assertThat(context("ardrone2", 3).dims()).isEqualTo(3);
        AppContext bare = new AppContext(0, 1, clock, new VariableHolder(clock, TraceSink.NONE),
                context("x", 2).shared(), List.of(), Obstacles.NONE, RandomSource.seeded(3), TraceSink.NONE);
        assertThat(bare.platform()).isEqualTo(AppContext.NO_PLATFORM);
        assertThat(bare.dims()).isEqualTo(2);
        assertThatThrownBy(() -> context("ardrone2", 4)).hasMessageContaining("2 or 3");
    }

    @Test
    void blockedReadsTheHoldersFlag() {
        VariableHolder holder = new VariableHolder(clock, TraceSink.NONE);
        VariableHolder.ControllerPort controller = holder.claimControllerPort();
        AppContext ctx = context("irobot-create", 2, holder);
        assertThat(ctx.blocked()).isFalse();
        controller.setBlocked(true);
        assertThat(ctx.blocked()).isTrue();
        ctx.doReachAvoid(LEADER);
        assertThat(ctx.blocked()).isFalse();
    }
}
