package org.starl.lang;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.RoundObstacle;
import org.starl.runtime.program.StarlProgram;
import org.starl.runtime.vars.ControlFlags;

/**
 * The built-ins for robots that share space, compiled and run on a manual clock: the unsafe
 * sets a program builds reach the controller, {@code platform()} and {@code blocked} read
 * what the robot is and what its controller said, and bad arguments stop the program with a
 * StarL run-time error.
 */
class SharedSpaceRunTest {

    private static Class<? extends StarlProgram> golden(String name) throws IOException {
        Path path = GoldenFiles.root().resolve("valid").resolve(name);
        return Robots.compile(name, StarlCompiler.read(path).text());
    }

    @Test
    void aGroundRobotAvoidsAColumnRoundTheOtherAndCallsAgainOnceBlocked() throws IOException {
        Robots group = new Robots(golden("shared-space.starl"), 2, List.of(), "irobot-create", 2);
        Robots.Robot robot = group.robot(0);
        group.robot(0).position.record(ItemPosition.of(1000, 1000), 0);
        group.robot(1).position.record(ItemPosition.of(1500, 1000), 0);
        group.start().run(2);

        assertThat(robot.log).containsExactly("on irobot-create");
        assertThat(robot.blocks).containsExactly("start", "go");
        // A ground robot keeps out of a column round robot 1; the target 500 mm ahead lies
        // within 200 mm of it, so the program moved it 1000 mm aside.
        assertThat(robot.holder.targetPos()).isEqualTo(ItemPosition.of(1500, 2000));
        assertThat(robot.holder.unsafePos().items())
                .containsExactly(RoundObstacle.column(ItemPosition.of(1500, 1000), 600));

        robot.controller.setFlags(ControlFlags.GAVE_UP);
        robot.controller.setBlocked(true);
        group.run(2);
        assertThat(robot.blocks).containsExactly("start", "go", "wait", "go");
        assertThat(robot.holder.reachAvoidCalls()).isEqualTo(2);
        assertThat(robot.holder.blocked()).as("cleared by the new call").isFalse();
    }

    @Test
    void anAircraftAvoidsABallAndCruisesAtItsHeight() throws IOException {
        Robots group = new Robots(golden("shared-space.starl"), 2, List.of(), "ardrone2", 3);
        Robots.Robot robot = group.robot(0);
        robot.position.record(new ItemPosition(1000, 1000, 0), 0);
        group.robot(1).position.record(new ItemPosition(1500, 1000, 0), 0);
        group.start().run(2);

        assertThat(robot.log).containsExactly("on ardrone2");
        // At 1 m the target (1500, 1000, 1000) is 400 mm from the sphere round robot 1: farther than 200.
        assertThat(robot.holder.targetPos()).isEqualTo(new ItemPosition(1500, 1000, 1000));
        assertThat(robot.holder.unsafePos().items())
                .containsExactly(RoundObstacle.ball(new ItemPosition(1500, 1000, 0), 600));
    }

    @Test
    void aNegativeRadiusStopsTheProgramWithAStarlError() {
        Class<? extends StarlProgram> type = Robots.compile("bad-radius.starl", """
                r: Float = 100.0
                go()
                    pre r > 0
                    eff r = r - 300
                        doReachAvoid(getPos(), union(0, ball(getPos(), r)))
                """);
        Robots group = new Robots(type, 1, List.of(), "irobot-create", 2);
        group.start().run(1);
        Robots.Robot robot = group.robot(0);
        assertThat(robot.executor.isStopped()).isTrue();
        assertThat(robot.stops).singleElement().asString()
                .contains("ball(p, r): the radius r must be a finite number >= 0, not -200.0");
        assertThat(robot.holder.reachAvoidCalls()).isZero();
        assertThat(robot.holder.unsafePos()).isEqualTo(Obstacles.NONE);
    }
}
