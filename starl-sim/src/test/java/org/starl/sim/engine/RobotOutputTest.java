package org.starl.sim.engine;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.StringWriter;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.starl.runtime.trace.TraceWriter;

class RobotOutputTest {
    private final long[] now = new long[2];
    private final boolean[] wrote = new boolean[2];
    private final RobotOutput[] outputs = {new RobotOutput(0, () -> now[0], wrote), new RobotOutput(1, () -> now[1], wrote)};

    private void write(int robot, long atMicros, String line) {
        now[robot] = atMicros;
        outputs[robot].append(line + "\n");
    }

    @Test
    void linesWrittenApartAreMergedByTimeThenRobotThenEachRobotsOwnOrder() {
        // Robot 1 ran its whole window first, as one thread may run it.
        write(1, 5, "r1 a");
        write(1, 20, "r1 b");
        write(0, 5, "r0 a");
        write(0, 5, "r0 b");
        write(0, 30, "r0 c");
        List<String> logs = new ArrayList<>();
        outputs[1].log(3, "r1 log");
        outputs[0].log(3, "r0 log");
        StringWriter out = new StringWriter();
        TraceWriter trace = new TraceWriter(out);
        RobotOutput.merge(outputs, wrote, trace, (robot, t, text) -> logs.add(t + " " + text));
        assertThat(out.toString()).isEqualTo("r0 a\nr0 b\nr1 a\nr1 b\nr0 c\n");
        assertThat(trace.lines()).isEqualTo(5);
        assertThat(logs).containsExactly("3 r0 log", "3 r1 log");

        // Emptied: the next window's lines follow, and a line written in pieces is one line.
        now[1] = 40;
        outputs[1].append("r1 ");
        outputs[1].append("d\nr1 e\n");
        RobotOutput.merge(outputs, wrote, trace, (robot, t, text) -> logs.add(text));
        assertThat(out.toString()).endsWith("r0 c\nr1 d\nr1 e\n");
        assertThat(trace.lines()).isEqualTo(7);
        assertThat(logs).hasSize(2);
    }

    @Test
    void aWindowInWhichOneRobotWroteGivesItsLinesAndLogsInItsOwnOrder() {
        write(1, 5, "r1 a");
        write(1, 5, "r1 b");
        write(1, 9, "r1 c");
        outputs[1].log(5, "r1 first");
        outputs[1].log(9, "r1 second");
        List<String> logs = new ArrayList<>();
        StringWriter out = new StringWriter();
        TraceWriter trace = new TraceWriter(out);
        RobotOutput.merge(outputs, wrote, trace, (robot, t, text) -> logs.add(robot + " " + t + " " + text));
        assertThat(out.toString()).isEqualTo("r1 a\nr1 b\nr1 c\n");
        assertThat(trace.lines()).isEqualTo(3);
        assertThat(logs).containsExactly("1 5 r1 first", "1 9 r1 second");

        assertThat(wrote).as("the marks are cleared by the merge").containsExactly(false, false);

        // Emptied: a window with nothing written writes nothing.
        RobotOutput.merge(outputs, wrote, trace, (robot, t, text) -> logs.add(text));
        assertThat(out.toString()).isEqualTo("r1 a\nr1 b\nr1 c\n");
        assertThat(logs).hasSize(2);

        // A line begun in one window and ended in the next is merged in the window that ends it.
        now[0] = 50;
        outputs[0].append("r0 ");
        RobotOutput.merge(outputs, wrote, trace, (robot, t, text) -> logs.add(text));
        assertThat(out.toString()).isEqualTo("r1 a\nr1 b\nr1 c\n");
        outputs[0].append("late\n");
        RobotOutput.merge(outputs, wrote, trace, (robot, t, text) -> logs.add(text));
        assertThat(out.toString()).endsWith("r1 c\nr0 late\n");
    }
}
