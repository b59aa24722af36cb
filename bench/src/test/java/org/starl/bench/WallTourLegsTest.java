package org.starl.bench;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.starl.runtime.geom.ItemPosition;
import org.starl.sim.check.Trace;

class WallTourLegsTest {
    private static final List<ItemPosition> TOUR = List.of(new ItemPosition(1000, 1000, 0),
            new ItemPosition(2000, 1000, 0), new ItemPosition(2000, 2000, 0), new ItemPosition(1000, 2000, 0));

    /**
     * A ground robot (q_d 50 mm): A is done 2.5 s after its call, 30 mm past it; B fails once and
     * is retried, done 2.6 s after its first call, 30 mm past it (at 5.0 s, 300 mm up, which a
     * ground robot's planar distances ignore); C is reached and passed by 45 mm but never done;
     * D is never called.
     */
    private static final String TRACE = """
            {"ev": "meta", "format": "starl-trace/1", "scenario": "hand", "seed": 1, "robots": [{"id": 0, "platform": "ground", "qdMm": 50, "dtS": 0.5, "radiusMm": 165, "dims": 2}]}
            {"ev": "pos", "t": 0.0, "robot": 0, "x": 0, "y": 1000, "z": 0, "yaw": 0}
            {"ev": "reachavoid", "t": 0.1, "robot": 0, "target": {"x": 1000, "y": 1000, "z": 0}, "unsafe": []}
            {"ev": "flags", "t": 0.1, "robot": 0, "active": true, "done": false, "failed": false}
            {"ev": "pos", "t": 1.0, "robot": 0, "x": 500, "y": 1000, "z": 0, "yaw": 0}
            {"ev": "pos", "t": 2.0, "robot": 0, "x": 960, "y": 1000, "z": 0, "yaw": 0}
            {"ev": "pos", "t": 2.2, "robot": 0, "x": 1030, "y": 1005, "z": 0, "yaw": 0}
            {"ev": "pos", "t": 2.4, "robot": 0, "x": 1010, "y": 990, "z": 0, "yaw": 0}
            {"ev": "flags", "t": 2.6, "robot": 0, "active": false, "done": true, "failed": false}
            {"ev": "pos", "t": 2.8, "robot": 0, "x": 1020, "y": 1000, "z": 0, "yaw": 0}
            {"ev": "reachavoid", "t": 3.0, "robot": 0, "target": {"x": 2000, "y": 1000, "z": 0}, "unsafe": []}
            {"ev": "flags", "t": 3.0, "robot": 0, "active": true, "done": false, "failed": false}
            {"ev": "pos", "t": 3.0, "robot": 0, "x": 1100, "y": 1000, "z": 0, "yaw": 0}
            {"ev": "pos", "t": 3.5, "robot": 0, "x": 1200, "y": 1000, "z": 0, "yaw": 0}
            {"ev": "flags", "t": 4.0, "robot": 0, "active": false, "done": false, "failed": true}
            {"ev": "reachavoid", "t": 4.1, "robot": 0, "target": {"x": 2000, "y": 1000, "z": 0}, "unsafe": []}
            {"ev": "flags", "t": 4.1, "robot": 0, "active": true, "done": false, "failed": false}
            {"ev": "pos", "t": 5.0, "robot": 0, "x": 2030, "y": 1000, "z": 300, "yaw": 0}
            {"ev": "pos", "t": 5.2, "robot": 0, "x": 2000, "y": 1040, "z": 0, "yaw": 0}
            {"ev": "pos", "t": 5.4, "robot": 0, "x": 2015, "y": 1000, "z": 0, "yaw": 0}
            {"ev": "flags", "t": 5.6, "robot": 0, "active": false, "done": true, "failed": false}
            {"ev": "reachavoid", "t": 6.0, "robot": 0, "target": {"x": 2000, "y": 2000, "z": 0}, "unsafe": []}
            {"ev": "flags", "t": 6.0, "robot": 0, "active": true, "done": false, "failed": false}
            {"ev": "pos", "t": 7.0, "robot": 0, "x": 2000, "y": 1500, "z": 0, "yaw": 0}
            {"ev": "pos", "t": 8.0, "robot": 0, "x": 2000, "y": 1980, "z": 0, "yaw": 0}
            {"ev": "pos", "t": 8.5, "robot": 0, "x": 2000, "y": 2045, "z": 0, "yaw": 0}
            {"ev": "pos", "t": 9.0, "robot": 0, "x": 2010, "y": 2010, "z": 0, "yaw": 0}
            {"ev": "end", "t": 10.0, "reason": "until"}
            """;

    @TempDir
    Path dir;

    private Trace.RobotTrace robot(String text) throws Exception {
        Path file = dir.resolve("hand.jsonl");
        Files.writeString(file, text);
        return Trace.read(file).robots().get(0);
    }

    @Test
    void measuresEachLegFromItsFirstCallToDoneAndItsOvershootAlongTheApproach() throws Exception {
        List<WallTourLegs.Leg> legs = WallTourLegs.of(robot(TRACE), TOUR);

        assertThat(legs).hasSize(4);
        assertThat(legs.get(0).timeS()).hasValueCloseTo(2.5, within(1e-9));
        assertThat(legs.get(0).overshootMm()).isCloseTo(30, within(1e-9));
        assertThat(legs.get(0).calls()).isEqualTo(1);
        assertThat(legs.get(1).timeS()).as("the retry stays in the leg").hasValueCloseTo(2.6, within(1e-9));
        assertThat(legs.get(1).overshootMm()).isCloseTo(30, within(1e-9));
        assertThat(legs.get(1).calls()).isEqualTo(2);
        assertThat(legs.get(2).done()).isFalse();
        assertThat(legs.get(2).overshootMm()).isCloseTo(45, within(1e-9));
        assertThat(legs.get(3).done()).isFalse();
        assertThat(legs.get(3).calls()).isZero();
        assertThat(legs.get(3).overshootMm()).isZero();
    }

    @Test
    void aTourWithALegNeverDoneIsNotFinished() throws Exception {
        List<WallTourLegs.Leg> legs = WallTourLegs.of(robot(TRACE), TOUR);

        List<Benchmark.Figure> figures = WallTourBenchmark.figures("ground", List.of(legs));

        assertThat(figures).contains(new Benchmark.Figure("ground: tours finished", 0, "of 1"),
                new Benchmark.Figure("ground → A: median", 2.5, "s"),
                new Benchmark.Figure("ground A → B: largest overshoot", 30, "mm"),
                new Benchmark.Figure("ground: retried legs", 1, "calls"));
        assertThat(figures).filteredOn(f -> f.name().equals("ground B → C: median"))
                .singleElement().satisfies(f -> assertThat(f.value()).isNaN());
    }

    @Test
    void anAircraftsOvershootCountsHeight() throws Exception {
        // The same robot flying: at 5.0 s it is 300 mm above B, so not within q_d; it first is at 5.2 s,
        // and from then on it is at most 15 mm past B.
        List<WallTourLegs.Leg> legs = WallTourLegs.of(robot(TRACE.replace("\"dims\": 2", "\"dims\": 3")), TOUR);

        assertThat(legs.get(1).overshootMm()).isCloseTo(15, within(1e-9));
        assertThat(legs.get(1).timeS()).hasValueCloseTo(2.6, within(1e-9));
    }

    @Test
    void aCallOffTheTourIsAnError() throws Exception {
        String offTour = TRACE.replace("\"target\": {\"x\": 2000, \"y\": 2000", "\"target\": {\"x\": 3000, \"y\": 2000");

        assertThatThrownBy(() -> WallTourLegs.of(robot(offTour), TOUR))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("not the tour's next point");
    }

    @Test
    void theMedianOfAnEvenCountIsTheMeanOfTheMiddleTwo() {
        assertThat(WallTourBenchmark.median(List.of(1.0, 2.0, 4.0, 9.0))).isEqualTo(3.0);
        assertThat(WallTourBenchmark.median(List.of(1.0, 2.0, 4.0))).isEqualTo(2.0);
    }
}
