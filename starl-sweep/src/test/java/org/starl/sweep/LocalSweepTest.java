package org.starl.sweep;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.stream.Stream;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The local sweep: the same rows on one thread or several, a resume that finishes what was stopped, the traces kept. */
class LocalSweepTest {
    /** 2 scenarios' worth: the tour with and without loss, 3 seeds; the goal asks for a variable, a log line, no violations. */
    private static final String SWEEP = """
            {"name": "tour", "scenarios": ["wall-tour.json"], "seeds": {"from": 1, "to": 3},
             "axes": [{"network.loss": [0, 0.3]}],
             "goal": {"ended": "allDone", "variables": {"leg": 4, "loc": "finished"}, "logged": ["reached way-point 3"],
                      "noViolations": ["D1", "D2", "F1", "F2", "A1"]}}""";

    @TempDir
    Path dir;

    private SweepFixture fixture;

    @BeforeEach
    void copyTheTour() throws Exception {
        fixture = SweepFixture.wallTour(dir, 60);
    }


    @Test
    void twoJobsGiveTheRowsOfOneAndOfEachRunMadeAlone() throws Exception {
        Sweep sweep = new SweepLoader().load(fixture.file("tour.json", SWEEP));
        LocalSweep.Summary one = new LocalSweep(sweep, dir.resolve("one"), 1, KeepTraces.none).run(LocalSweep.Listener.SILENT);
        LocalSweep.Summary two = new LocalSweep(sweep, dir.resolve("two"), 2, KeepTraces.none).run(LocalSweep.Listener.SILENT);
        assertThat(one).isEqualTo(new LocalSweep.Summary(6, 0, 6, 0, false));
        assertThat(two).isEqualTo(one);
        List<Map<String, Object>> rows = TableRows.ofDatabase(dir.resolve("one"));
        assertThat(TableRows.ofDatabase(dir.resolve("two"))).isEqualTo(rows);
        assertThat(TableRows.ofParquet(dir.resolve("two"))).isEqualTo(rows);
        RunExecutor alone = new RunExecutor(sweep);
        List<Map<String, Object>> each = new ArrayList<>();
        for (RunSpec spec : sweep.runs()) {
            each.add(TableRows.of(alone.run(spec, null)));
        }
        assertThat(rows).isEqualTo(each);
        assertThat(rows).extracting(row -> row.get("goal_met")).containsOnly(true);
        assertThat(rows).extracting(row -> row.get("network_loss")).containsExactly(0.0, 0.0, 0.0, 0.3, 0.3, 0.3);
    }

    @Test
    void aStoppedSweepResumesWhereItStoppedAndEndsWithTheRowsOfAnUninterruptedOne() throws Exception {
        Sweep sweep = new SweepLoader().load(fixture.file("tour.json", SWEEP));
        Path out = dir.resolve("out");
        AtomicInteger seen = new AtomicInteger();
        LocalSweep[] first = new LocalSweep[1];
        first[0] = new LocalSweep(sweep, out, 1, KeepTraces.none);
        LocalSweep.Summary stopped = first[0].run(new LocalSweep.Listener() {
            @Override
            public void started(int runs, int skipped) {
            }

            @Override
            public void finished(RunRow row, boolean failed) {
                if (seen.incrementAndGet() == 2) {
                    first[0].cancel();
                }
            }
        });
        assertThat(stopped.cancelled()).isTrue();
        // Rows are committed in groups: the second row's group may hold a third.
        assertThat(stopped.ran()).isBetween(2, 5);
        assertThat(TableRows.ofDatabase(out)).hasSize(stopped.ran());
        assertThat(out.resolve(ResultsTable.PARQUET)).doesNotExist();

        int[] skippedSeen = new int[1];
        LocalSweep.Summary resumed = new LocalSweep(sweep, out, 2, KeepTraces.none).run(new LocalSweep.Listener() {
            @Override
            public void started(int runs, int skipped) {
                skippedSeen[0] = skipped;
            }

            @Override
            public void finished(RunRow row, boolean failed) {
            }
        });
        assertThat(skippedSeen[0]).isEqualTo(stopped.ran());
        assertThat(resumed).isEqualTo(new LocalSweep.Summary(6, stopped.ran(), 6 - stopped.ran(), 0, false));
        new LocalSweep(sweep, dir.resolve("whole"), 2, KeepTraces.none).run(LocalSweep.Listener.SILENT);
        assertThat(TableRows.ofDatabase(out)).isEqualTo(TableRows.ofDatabase(dir.resolve("whole")));
        assertThat(TableRows.ofParquet(out)).isEqualTo(TableRows.ofDatabase(dir.resolve("whole")));
    }

    @Test
    void aDirectoryOfAnotherSweepIsRefusedAndNothingRuns() throws Exception {
        Sweep sweep = new SweepLoader().load(fixture.file("tour.json", SWEEP));
        Path out = dir.resolve("out");
        new LocalSweep(sweep, out, 2, KeepTraces.none).run(LocalSweep.Listener.SILENT);
        Sweep changed = new SweepLoader().load(fixture.file("tour.json", SWEEP.replace("\"to\": 3", "\"to\": 4")));
        assertThatThrownBy(() -> new LocalSweep(changed, out, 2, KeepTraces.none).run(LocalSweep.Listener.SILENT))
                .isInstanceOf(SweepException.class)
                .hasMessageContaining("results.duckdb: holds the results of sweep 'tour'")
                .hasMessageContaining("give another directory (-o)");
        assertThat(TableRows.ofDatabase(out)).hasSize(6);
    }

    @Test
    void theTracesOfFailedRunsAreKeptAndNamedInTheirRows() throws Exception {
        // A goal no run meets: every run fails, so every trace is kept.
        Sweep sweep = new SweepLoader().load(fixture.file("tour.json", SWEEP.replace("\"leg\": 4", "\"leg\": 5")));
        Path out = dir.resolve("out");
        LocalSweep.Summary summary = new LocalSweep(sweep, out, 2, KeepTraces.failed).run(LocalSweep.Listener.SILENT);
        assertThat(summary.failed()).isEqualTo(6);
        List<Map<String, Object>> rows = TableRows.ofDatabase(out);
        assertThat(rows).extracting(row -> row.get("goal_missed"))
                .containsOnly("leg is 4 at 1 of 1 robots, not 5");
        assertThat(rows).extracting(row -> row.get("trace")).containsExactly("traces/run-000000.jsonl",
                "traces/run-000001.jsonl", "traces/run-000002.jsonl", "traces/run-000003.jsonl",
                "traces/run-000004.jsonl", "traces/run-000005.jsonl");
        try (Stream<Path> traces = Files.list(out.resolve(LocalSweep.TRACES))) {
            assertThat(traces.map(p -> p.getFileName().toString())).hasSize(6).allMatch(name -> name.endsWith(".jsonl"));
        }
        Path passing = dir.resolve("passing");
        new LocalSweep(new SweepLoader().load(fixture.file("tour.json", SWEEP)), passing, 2, KeepTraces.failed)
                .run(LocalSweep.Listener.SILENT);
        assertThat(TableRows.ofDatabase(passing)).extracting(row -> row.get("trace")).containsOnlyNulls();
        try (Stream<Path> traces = Files.list(passing.resolve(LocalSweep.TRACES))) {
            assertThat(traces).isEmpty();
        }
    }

    @Test
    void aGoalNamingAVariableNoProgramHasIsRefusedBeforeAnyRun() throws Exception {
        Path file = fixture.file("tour.json", SWEEP.replace("\"leg\": 4", "\n \"legs\": 4"));
        Sweep sweep = new SweepLoader().load(file);
        Path out = dir.resolve("out");
        assertThatThrownBy(() -> new LocalSweep(sweep, out, 2, KeepTraces.all).run(LocalSweep.Listener.SILENT))
                .isInstanceOf(SweepException.class)
                .hasMessage(file + ":4:2: goal.variables.legs: robot 0 of wall-tour.json runs tour.starl, which has no "
                        + "variable 'legs'; it has loc, route, leg");
        assertThat(out).doesNotExist();
    }
}
