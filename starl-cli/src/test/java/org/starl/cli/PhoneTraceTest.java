package org.starl.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.StringWriter;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.starl.platforms.android.app.PhoneTrace;
import org.starl.platforms.irobotcreate.IRobotCreate;
import org.starl.runtime.geom.BoxObstacle;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.PlanarPoint;
import org.starl.runtime.geom.PrismObstacle;
import org.starl.runtime.geom.RoundObstacle;
import org.starl.runtime.platform.PlatformParameters;
import org.starl.runtime.trace.TraceSink;
import org.starl.sim.trace.TraceWriter;

/**
 * The phone writes its trace with a writer of its own (the simulator's is not shipped to the
 * phone); given the same events it must write the very bytes the simulator's writer does, so
 * that every reader of traces reads a phone's.
 */
class PhoneTraceTest {
    private static final long ORIGIN = 1_765_000_000_123_456L;

    @Test
    void writesTheSameBytesAsTheSimulatorsTraceWriter() {
        IRobotCreate create = new IRobotCreate();
        PlatformParameters p = create.defaults();
        StringWriter simulator = new StringWriter();
        TraceWriter writer = new TraceWriter(simulator);
        writer.header("starl-android robot 3", 3, List.of(new TraceWriter.RobotHeader(3, create.name(), p.qdMm(),
                p.dtS(), p.radiusMm(), p.dims())));
        StringWriter phone = new StringWriter();
        PhoneTrace trace = new PhoneTrace(phone, 3, create.name(), p);

        play(writer.forRobot(3), 0);
        play(trace, ORIGIN);
        writer.end(9_000_001, "stopped from the phone");
        trace.finish(ORIGIN + 9_000_001, "stopped from the phone");

        assertThat(phone.toString()).isEqualTo(simulator.toString());
        assertThat(phone.toString().lines().count()).isEqualTo(14);
        assertThat(trace.failure()).isNull();
    }

    /** Every kind of event a robot reports, with values that test the spelling of numbers and text. */
    private static void play(TraceSink sink, long origin) {
        Obstacles unsafe = new Obstacles(List.of(
                new BoxObstacle(new ItemPosition(-10.0004, 0, 0), new ItemPosition(3200.5, 3000.125, 3000)),
                new PrismObstacle(List.of(new PlanarPoint(0, 0), new PlanarPoint(100, 0), new PlanarPoint(50, 86.6025)),
                        0, 500),
                RoundObstacle.column(new ItemPosition(400, 400, 0), 120.25),
                RoundObstacle.ball(new ItemPosition(1, 2, 3), 0.0005)));
        sink.position(origin, new ItemPosition(500, 500.0005, 0), -1.2345675);
        sink.position(origin + 50_000, new ItemPosition(-0.0001, 1e6, 0), Double.NaN);
        sink.reachAvoid(origin + 60_000, new ItemPosition(1200, 800, 0), unsafe);
        sink.flags(origin + 60_001, true, false, false);
        sink.planFound(origin + 70_000, List.of(new ItemPosition(500, 500, 0), new ItemPosition(1200, 800, 0)),
                761.577, 42);
        sink.planGaveUp(origin + 80_000, "blocked", 0);
        sink.block(origin + 90_000, "pick");
        sink.shared(origin + 100_000, "sharedIndex", -1, 2L);
        sink.shared(origin + 100_001, "ratio", 0, 0.1 + 0.2);
        sink.shared(origin + 100_002, "where", 1, List.of(new ItemPosition(1, 2, 3), "a\"b", true, Double.NaN));
        sink.log(origin + 1_000_000, "tab\there \"quoted\" back\\slash line\nbreak \u0001 lone \ud800 pair \ud83e\udd16");
        sink.programStopped(origin + 2_000_000, "block pick: index 3 out of bounds");
    }
}
