package org.starl.sim.trace;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.RoundObstacle;
import org.starl.sim.check.Trace;

/** One reader, two readings: each decodes what its projection uses and refuses a trace only for that. */
class TraceReaderTest {
    private static final String HEADER = "{\"ev\":\"meta\",\"scenario\":\"s\",\"seed\":7,\"robots\":[{\"id\":0,"
            + "\"platform\":\"irobot-create\",\"qdMm\":50,\"dtS\":1,\"radiusMm\":165,\"dims\":2}]}";
    private static final String POS = "{\"ev\":\"pos\",\"t\":1,\"robot\":0,\"x\":10,\"y\":20,\"z\":0,\"yaw\":0.5}";
    private static final String CALL = "{\"ev\":\"reachavoid\",\"t\":2,\"robot\":0,\"target\":{\"x\":1,\"y\":2,\"z\":0},"
            + "\"unsafe\":[{\"type\":\"ball\",\"center\":[0,0,0],\"radiusMm\":5}]}";
    private static final String PLAN = "{\"ev\":\"plan\",\"t\":2,\"robot\":0,\"waypoints\":[{\"x\":1,\"y\":2,\"z\":0}]}";
    private static final String END = "{\"ev\":\"end\",\"t\":3,\"reason\":\"time\"}";

    @TempDir
    Path dir;

    private Path write(String... lines) throws IOException {
        return Files.writeString(dir.resolve("t.jsonl"), String.join("\n", lines) + "\n");
    }

    @Test
    void bothProjectionsComeFromOneModel() throws Exception {
        Path file = write(HEADER, POS, CALL, PLAN, END);
        TraceModel model = new TraceReader().read(file, TraceReader.Reading.CHECKED_EVENTS);
        assertThat(model.robots()).singleElement().satisfies(robot -> assertThat(robot.events()).containsExactly(
                new TraceModel.Pose(1, new ItemPosition(10, 20, 0), 0.5),
                new TraceModel.Call(2, new ItemPosition(1, 2, 0), new Obstacles(List.of(
                        RoundObstacle.ball(ItemPosition.ORIGIN, 5))))));
        assertThat(model.endReason()).isEqualTo("time");
        assertThat(model.completeness().complete()).isTrue();
        Trace trace = Trace.of(model);
        assertThat(trace.endS()).isEqualTo(3);
        assertThat(trace.robots().get(0).events()).hasSize(2);

        RecordedRun run = RecordedRun.read(file);
        assertThat(run.seed()).isEqualTo(7);
        assertThat(run.robots().get(0).poses()).containsExactly(new RecordedRun.Sample(1, 10, 20, 0, 0.5));
        assertThat(run.robots().get(0).plans()).containsExactly(
                new RecordedRun.Plan(2, List.of(new ItemPosition(1, 2, 0))));
        assertThat(run.robots().get(0).calls()).containsExactly(new RecordedRun.Call(2, new ItemPosition(1, 2, 0)));
    }

    @Test
    void eachReadingRefusesOnlyWhatItReads() throws Exception {
        Path badPlan = write(HEADER, POS, PLAN.replace("\"y\":2,", ""), END);
        assertThat(Trace.read(badPlan).robots().get(0).events()).hasSize(1);
        assertThatThrownBy(() -> RecordedRun.read(badPlan)).isInstanceOf(TraceFormatException.class)
                .hasMessage(badPlan + ":3:43: waypoints[0]: missing field 'y'");

        Path badUnsafe = write(HEADER, POS, CALL.replace("\"radiusMm\":5", "\"radiusMm\":\"five\""), END);
        assertThat(RecordedRun.read(badUnsafe).robots().get(0).calls()).hasSize(1);
        assertThatThrownBy(() -> Trace.read(badUnsafe)).isInstanceOf(TraceFormatException.class)
                .hasMessageEndingWith(": unsafe[0].radiusMm: must be a number");
    }

    @Test
    void theReadingWithVariablesKeepsEachRobotsLastValueAndTheEndReason() throws Exception {
        String leg0 = "{\"ev\":\"var\",\"t\":0,\"robot\":0,\"name\":\"leg\",\"value\":0}";
        String leg2 = "{\"ev\":\"var\",\"t\":2.5,\"robot\":0,\"name\":\"leg\",\"value\":2}";
        String loc = "{\"ev\":\"var\",\"t\":2.5,\"robot\":0,\"name\":\"loc\",\"value\":\"wait\"}";
        String here = "{\"ev\":\"var\",\"t\":2.6,\"robot\":0,\"name\":\"here\",\"value\":true}";
        Path file = write(HEADER, leg0, POS, CALL, leg2, loc, here, END);
        Trace plain = Trace.read(file);
        assertThat(plain.robots().get(0).variables()).isEmpty();
        assertThat(plain.endReason()).isEqualTo("time");
        Trace withVariables = Trace.readWithVariables(file);
        // The checker's events are the same either way.
        assertThat(withVariables.robots().get(0).events()).isEqualTo(plain.robots().get(0).events());
        assertThat(withVariables.robots().get(0).variables()).containsExactly(
                java.util.Map.entry("here", new Trace.LastValue(2.6, "true", 1)),
                java.util.Map.entry("leg", new Trace.LastValue(2.5, "2", 2)),
                java.util.Map.entry("loc", new Trace.LastValue(2.5, "\"wait\"", Double.NaN)));

        // A var line the checker does not read does not stop it; the reading that reads it names the line.
        Path badVar = write(HEADER, POS, "{\"ev\":\"var\",\"t\":1,\"robot\":0,\"name\":\"leg\"}", END);
        assertThat(Trace.read(badVar).robots().get(0).events()).hasSize(1);
        assertThatThrownBy(() -> Trace.readWithVariables(badVar)).isInstanceOf(TraceFormatException.class)
                .hasMessage(badVar + ":3: missing field 'value'");
    }
}
