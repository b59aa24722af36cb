package org.starl.sim.trace;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.starl.runtime.geom.BoxObstacle;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.PlanarPoint;
import org.starl.runtime.geom.PrismObstacle;
import org.starl.runtime.geom.RoundObstacle;
import org.starl.runtime.trace.TraceWriter;
import org.starl.sim.check.Trace;
import org.starl.sim.trace.TraceFormatException;

/**
 * Every obstacle the runtime knows goes into a trace (the world's and each call's unsafe set)
 * and comes back out of both readers as it went in.
 */
class ObstacleTraceTest {
    private static final BoxObstacle WALL = new BoxObstacle(new ItemPosition(2300, 0, 0),
            new ItemPosition(2700, 2000, 3000));
    private static final PrismObstacle UNBOUNDED_TRIANGLE = new PrismObstacle(
            List.of(new PlanarPoint(0, 0), new PlanarPoint(500, 0), new PlanarPoint(0, 500)),
            Double.NEGATIVE_INFINITY, Double.POSITIVE_INFINITY);
    private static final RoundObstacle BALL = RoundObstacle.ball(new ItemPosition(1000.25, 1500, 1000), 600);
    private static final RoundObstacle COLUMN = RoundObstacle.column(new ItemPosition(4000, 2500.5, 0), 350.125);

    @TempDir
    Path dir;

    private Path write(Obstacles world, Obstacles unsafe) throws Exception {
        StringWriter text = new StringWriter();
        TraceWriter writer = new TraceWriter(text);
        writer.header("round", 1, List.of(new TraceWriter.RobotHeader(0, "ardrone2", 150, 1, 340, 3)));
        writer.world(ItemPosition.ORIGIN, new ItemPosition(5000, 3000, 3000), world, List.of());
        writer.forRobot(0).reachAvoid(100_000, new ItemPosition(4000, 1000, 1000), unsafe);
        writer.end(200_000, "time");
        Path file = dir.resolve("round.jsonl");
        Files.writeString(file, text.toString());
        return file;
    }

    @Test
    void aBallAndAColumnAreWrittenWithTheirCentreAndRadius() throws Exception {
        List<String> lines = Files.readAllLines(write(new Obstacles(List.of(COLUMN)),
                new Obstacles(List.of(WALL, BALL))));
        assertThat(lines.get(1)).contains(
                "\"obstacles\":[{\"type\":\"column\",\"center\":[4000,2500.5,0],\"radiusMm\":350.125}]");
        assertThat(lines.get(2)).isEqualTo("{\"ev\":\"reachavoid\",\"t\":0.1,\"robot\":0,"
                + "\"target\":{\"x\":4000,\"y\":1000,\"z\":1000},\"unsafe\":["
                + "{\"type\":\"box\",\"min\":[2300,0,0],\"max\":[2700,2000,3000]},"
                + "{\"type\":\"ball\",\"center\":[1000.25,1500,1000],\"radiusMm\":600}]}");
    }

    @Test
    void theCheckersReaderGetsBackEveryCallsUnsafeSet() throws Exception {
        Obstacles unsafe = new Obstacles(List.of(WALL, UNBOUNDED_TRIANGLE, BALL, COLUMN));
        Trace trace = Trace.read(write(Obstacles.NONE, unsafe));
        assertThat(trace.robots().get(0).events()).singleElement()
                .isEqualTo(new Trace.Call(0.1, new ItemPosition(4000, 1000, 1000), unsafe));
    }

    @Test
    void theReplaysReaderGetsBackTheWorldsObstacles() throws Exception {
        Obstacles world = new Obstacles(List.of(WALL, UNBOUNDED_TRIANGLE, BALL, COLUMN));
        RecordedRun run = RecordedRun.read(write(world, Obstacles.NONE));
        assertThat(run.obstacles()).isEqualTo(world);
    }

    @Test
    void aBallWithANegativeRadiusIsAFormatErrorOfItsLine() throws Exception {
        Path file = write(new Obstacles(List.of(BALL)), new Obstacles(List.of(BALL)));
        Files.writeString(file, Files.readString(file).replace("\"radiusMm\":600", "\"radiusMm\":-1"));
        assertThatThrownBy(() -> Trace.read(file)).isInstanceOf(TraceFormatException.class)
                .hasMessage(file + ":3:86: unsafe[0]: a malformed ball: the radius of a round obstacle must be a finite number "
                        + ">= 0, not -1.0");
        assertThatThrownBy(() -> RecordedRun.read(file)).isInstanceOf(TraceFormatException.class)
                .hasMessage(file + ":2:71: obstacles[0]: a malformed ball: the radius of a round obstacle must be a finite number "
                        + ">= 0, not -1.0");
        Files.writeString(file, Files.readString(file).replace("\"radiusMm\":-1", "\"radius\":600"));
        assertThatThrownBy(() -> Trace.read(file)).hasMessage(file + ":3:86: unsafe[0]: missing field 'radiusMm'");
        assertThatThrownBy(() -> RecordedRun.read(file)).hasMessage(file + ":2:71: obstacles[0]: missing field 'radiusMm'");
    }
}
