package org.starl.lang;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Path;
import java.util.Collections;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.program.StarlProgram;
import org.starl.runtime.vars.ControlFlags;

/**
 * The two example programs of the paper, compiled and run on a manual clock: they step
 * through their blocks as Figures 1 and 5 describe.
 */
class ExamplesRunTest {

    private static Class<? extends StarlProgram> example(String name) throws IOException {
        Path path = GoldenFiles.root().resolve("valid").resolve(name);
        return Robots.compile(name, StarlCompiler.read(path).text());
    }

    @Test
    void formationInitialisesThenUpdatesThenWaitsSixTimesAndUpdatesAgain() throws IOException {
        Robots group = new Robots(example("formation.starl"), 3, List.of());
        Robots.Robot robot = group.robot(0);
        // The controller is already attempting progress, so 'update' (pre ... || !active) waits for 'initialize'.
        group.robots.forEach(r -> r.controller.setFlags(ControlFlags.STARTED));
        robot.position.record(new ItemPosition(1000, 0, 0), 0);
        group.start().run(14); // the first iteration runs at once: 15 in all

        List<String> expected = new java.util.ArrayList<>();
        expected.add("initialize");
        for (int round = 0; round < 2; round++) {
            expected.add("update");
            expected.addAll(Collections.nCopies(6, "wait"));
        }
        assertThat(robot.blocks).containsExactlyElementsOf(expected);
        assertThat(robot.executor.isStopped()).isFalse();
        // Every robot published its position in its own sharedsw slot, and all replicas agree.
        assertThat(group.robot(1).shared.view()).containsEntry("pos[0]", new ItemPosition(1000, 0, 0));
        assertThat(robot.holder.reachAvoidCalls()).isEqualTo(2);
    }

    @Test
    void formationSendsEachRobotToTheBisectorOfTheOppositeEdge() throws IOException {
        Robots group = new Robots(example("formation.starl"), 3, List.of());
        group.robots.forEach(r -> r.controller.setFlags(ControlFlags.STARTED));
        group.robot(0).position.record(new ItemPosition(0, 0, 0), 0);
        group.robot(1).position.record(new ItemPosition(1000, 0, 0), 0);
        group.robot(2).position.record(new ItemPosition(1000, 1000, 0), 0);
        group.start().run(2);

        // Robot 0's opposite edge joins robots 1 and 2: the line x = 1000, midpoint (1000, 500).
        // len = 1500 along the bisector, towards robot 0: (1000 - 1500, 500).
        ItemPosition target = group.robot(0).holder.targetPos();
        assertThat(target.x()).isCloseTo(-500, org.assertj.core.data.Offset.offset(1e-9));
        assertThat(target.y()).isCloseTo(500, org.assertj.core.data.Offset.offset(1e-9));
    }

    @Test
    void waypointRacePicksTheGroupsWaypointAndMovesOnWhenDone() throws IOException {
        List<ItemPosition> waypoints = List.of(new ItemPosition(100, 0, 0), new ItemPosition(200, 0, 0),
                new ItemPosition(300, 0, 0));
        Robots group = new Robots(example("waypoint-race.starl"), 2, waypoints);
        Robots.Robot first = group.robot(0);
        Robots.Robot second = group.robot(1);
        group.start().run(3);
        assertThat(first.blocks).containsExactly("initialize", "pick");
        assertThat(first.holder.targetPos()).isEqualTo(waypoints.get(0));
        assertThat(second.holder.targetPos()).isEqualTo(waypoints.get(0));

        // Robot 0 reaches the way-point: 'wait' fires and moves the whole group on.
        first.controller.setFlags(ControlFlags.DONE);
        group.run(1);
        assertThat(first.blocks).containsExactly("initialize", "pick", "wait");
        assertThat(second.shared.view()).containsEntry("sharedIndex", 1L);
        group.run(1);
        assertThat(first.holder.targetPos()).isEqualTo(waypoints.get(1));
        assertThat(second.blocks).containsExactly("initialize", "pick", "pick");
        assertThat(second.holder.targetPos()).isEqualTo(waypoints.get(1));

        // Robot 1 gets the next one; after the last way-point nothing is enabled.
        second.controller.setFlags(ControlFlags.DONE);
        group.run(2);
        assertThat(first.holder.targetPos()).isEqualTo(waypoints.get(2));
        first.controller.setFlags(ControlFlags.DONE);
        second.controller.setFlags(ControlFlags.STARTED);
        group.run(3);
        assertThat(first.shared.view()).containsEntry("sharedIndex", 3L);
        assertThat(first.executor.idleIterations()).isPositive();
        assertThat(first.executor.isStopped()).isFalse();
    }
}
